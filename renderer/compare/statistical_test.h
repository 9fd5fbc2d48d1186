// The statistical comparison of a Monte Carlo render against a reference that carries the
// variance of each pixel's mean (the renderer's "variance" AOV, variance.R/G/B): every
// difference is measured against the noise, and the image passes when its differences are
// what the noise explains. So a low-spp test render can be checked against a high-spp reference
// without loose global tolerances.
//
// Per pixel and channel, Welch's t = (t - r) / sqrt(var_t + var_r + floor^2), with
//   var_r  the reference's variance of the mean;
//   var_t  the test's: the larger of its own variance channel (if it has one) and the
//          reference's per-sample variance scaled to the test's sample count, var_r * n_r / n_t.
//          The scaled one is what makes a low-spp pixel whose few samples happened to agree (so
//          its own estimate is 0 or tiny, e.g. a silhouette pixel all of whose samples missed)
//          count as noisy as it is; its own estimate is what keeps a firefly (one rare bright
//          sample, which the estimate includes) from looking significant. n_r / n_t comes from
//          the pixel's own counts where an image has an spp channel (an adaptively sampled
//          render's), else from the files' samplesPerPixel attributes, or else from the images
//          themselves as sum(var_t) / sum(var_r);
//   floor  relativeFloor * max(|t|, |r|) and absoluteFloor added in quadrature: a variance of 0
//          (every sample agreed, e.g. a constant background) does not make a rounding
//          difference (half-float storage is exact to 2^-11) infinitely significant.
// Its p-value is Student's with the Welch-Satterthwaite degrees of freedom (each variance
// estimated from n - 1 degrees of freedom of the samples it came from, as Mitsuba 3's render
// tests and Jung et al. 2020, "Detecting bias in Monte Carlo renderers using Welch's t-test",
// do): a variance from 4 samples is itself uncertain, and the normal tail would overstate a
// difference measured against it. A pixel's p is that of its smallest channel p,
// Sidak-corrected over its channels. With N pixels and a family-wise false-alarm level beta,
// split evenly over four rules, the image fails when
//   1. the count of pixels with p < alpha is above the (1 - beta/4) quantile of
//      Binomial(N, alpha): more outliers than noise explains;
//   2. a single pixel has p < beta / (4 N) (Bonferroni): one difference no noise explains;
//   3. a channel's mean weighted difference over the image, x = w (t - r), is significant by
//      the one-sample t-test, its standard error estimated from the scatter of the N values x
//      themselves or, when larger, from the scatter of the tiles' sums (Student's t with N - 1
//      degrees of freedom, two-sided at beta / (4 channels)): a small change everywhere (a
//      light 2% brighter), too small for any one pixel;
//   4. the same over one kBiasTile-square tile (edge tiles take the remainder), its standard
//      error from the scatter of x over its 3 x 3 tile neighbourhood, at beta / (4 tiles
//      channels): a change in one region (an object moved by a pixel or two).
// Rules 3 and 4 do not trust the variance channels for the noise of a sum: heavy-tailed pixel
// errors (rare bright paths) make s^2 / n from 16 or 256 samples a poor estimate per pixel, but
// the scatter of thousands of independent differences measures their sum's noise directly
// (the renders' estimates are unbiased and their pixels independent: the per-pixel scrambled
// sampler and the box filter make them so). The weight w only makes quiet pixels count more;
// it is 1 / sqrt of the reference's noise (scaled to the test's samples, plus the floors)
// averaged over the pixel's eight neighbours, never the pixel's own: the reference's own
// variance estimate correlates with its value (where a pixel's few bright paths were missed,
// both are low), and weighing each difference by it, as this test did before, biased the
// image's sum by 3-5 standard errors on ordinary renders (issue 16). The neighbours' noise is
// independent of the pixel's difference, so the weighted mean is 0 exactly when the renders
// agree.
//
// The reference must have at least kMinimumReferenceSamples samples per pixel and at least as
// many as the test: the calibration (benchmarks/statistical_calibration.py; figures in
// benchmarks/README.md) measured the false-alarm rate over that range, and a reference with
// fewer is refused (NoisyReferenceError) rather than judged by an unmeasured test.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "renderer/compare/channel_set.h"
#include "renderer/compare/thresholds.h"
#include "renderer/image/image.h"

namespace versor {

/// The channel of each pixel's sample count (the renderer's "spp" AOV, which adaptive sampling
/// writes): where an image has it, n_r / n_t and the degrees of freedom are the pixel's own.
inline constexpr const char* kSampleCountChannel = "spp";

/// Rule 4's tiles are this many pixels square.
inline constexpr int kBiasTile = 8;

/// The fewest samples per pixel a reference may have (see the file comment for why).
inline constexpr double kMinimumReferenceSamples = 64;

/// A reference too noisy to support a verdict: fewer samples per pixel than
/// kMinimumReferenceSamples or than the test. The comparison's exit status 2, with the reason.
class NoisyReferenceError : public Error {
public:
    using Error::Error;
};

/// The statistical test's parameters.
struct StatisticalOptions {
    /// Per-pixel two-sided level: a pixel with p below it is an outlier.
    double alpha = 0.01;
    /// The chance that two renders of the same scene are called different (all rules together).
    double familyLevel = 1e-3;
    /// Smallest standard error, as a share of the pixel's value and as an absolute value.
    double relativeFloor = 1e-3;
    double absoluteFloor = 1e-4;
    /// Samples per pixel of each image, if known (Versor writes "samplesPerPixel").
    std::optional<double> testSamples;
    std::optional<double> referenceSamples;
};

/// What the test found in one channel set.
struct StatisticalResult {
    std::uint64_t pixels = 0;
    /// Pixels with p < alpha, and how many of them noise explains (rule 1).
    std::uint64_t outliers = 0;
    std::uint64_t allowedOutliers = 0;
    /// The smallest pixel p-value, where it is, and the limit of rule 2.
    double smallestP = 1;
    int smallestX = 0;
    int smallestY = 0;
    double extremeLimit = 0;
    /// Rule 3 per channel: the t statistic of the mean difference over the image, and the limit.
    std::vector<double> biasZ;
    double biasLimit = 0;
    /// Rule 4: the t statistic of the tile furthest beyond its limit, where the tile starts, and
    /// its limit.
    double largestTileZ = 0;
    int largestTileX = 0;
    int largestTileY = 0;
    double tileLimit = 0;
    /// Per channel, sum(t) / sum(r) - 1, to say how big a bias is.
    std::vector<double> relativeBias;
    /// n_r / n_t used for the test's noise (0 if unknown), and where it came from:
    /// "spp" (per pixel, from an image's spp channel; the mean ratio is given),
    /// "samplesPerPixel", "variance" (estimated from the images) or "none".
    double sampleRatio = 0;
    std::string sampleRatioSource = "none";
    /// Whether the test image's own variance channels were used.
    bool testVariance = false;
    /// Per pixel, rows from the top: the normal |z| of the pixel's p divided by the |z| at which
    /// it would be an outlier (above 1 exactly for the outliers); the heat-map's input.
    std::vector<float> ratios;
    SetVerdict verdict;
};

/// The variance channel names of `set` ("R" -> "variance.R"), if `image` has all of them.
std::optional<std::vector<std::string>> varianceChannels(const Image& image, const ChannelSet& set);

/// Runs the test (rules in the file comment) over `set`. Throws ChannelMismatchError naming
/// `referencePath` if the reference lacks the set's variance channels.
StatisticalResult statisticalTest(const Image& test, const Image& reference, const std::string& referencePath,
                                  const ChannelSet& set, const StatisticalOptions& options);

/// The smallest k with P(X > k) <= tail for X ~ Binomial(n, p).
std::uint64_t binomialUpperQuantile(std::uint64_t n, double p, double tail);

/// The z with P(|Z| > z) = p for a standard normal Z (two-sided), p in (0, 1].
double twoSidedNormalQuantile(double p);

/// P(|T| > t) for Student's T with `dof` degrees of freedom (any positive real; infinite is
/// the normal).
double twoSidedStudentP(double t, double dof);

/// The t with P(|T| > t) = p for Student's T with `dof` degrees of freedom.
double twoSidedStudentQuantile(double p, double dof);

/// Throws NoisyReferenceError naming `referencePath` when the reference's sample count (if
/// known) is below kMinimumReferenceSamples or below the test's.
void checkReferenceSamples(const std::string& referencePath, const StatisticalOptions& options);

}  // namespace versor
