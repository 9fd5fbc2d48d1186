// The statistical comparison of a Monte Carlo render against a reference that carries the
// variance of each pixel's mean (the renderer's "variance" AOV, variance.R/G/B): every
// difference is measured in standard errors, and the image passes when its differences are
// what the noise explains. So a low-spp test render can be checked against a high-spp reference
// without loose global tolerances.
//
// Per pixel and channel, z = (t - r) / sqrt(var_t + var_r + floor^2), with
//   var_r  the reference's variance of the mean;
//   var_t  the test's: the larger of its own variance channel (if it has one) and the
//          reference's per-sample variance scaled to the test's sample count, var_r * n_r / n_t.
//          The scaled one is what makes a low-spp pixel whose few samples happened to agree (so
//          its own estimate is 0 or tiny, e.g. a silhouette pixel all of whose samples missed)
//          count as noisy as it is; its own estimate is what keeps a firefly (one rare bright
//          sample, which the estimate includes) from looking significant. n_r / n_t comes from
//          the files' samplesPerPixel attributes, or else from the images themselves as
//          sum(var_t) / sum(var_r);
//   floor  relativeFloor * max(|t|, |r|) and absoluteFloor added in quadrature: a variance of 0
//          (every sample agreed, e.g. a constant background) does not make a rounding
//          difference (half-float storage is exact to 2^-11) infinitely significant.
// A pixel's p-value is the two-sided normal p of its largest |z|, Sidak-corrected over its
// channels. With N pixels and a family-wise false-alarm level beta, split evenly over four
// rules, the image fails when
//   1. the count of pixels with p < alpha is above the (1 - beta/4) quantile of
//      Binomial(N, alpha): more outliers than noise explains;
//   2. a single pixel has p < beta / (4 N) (Bonferroni): one difference no noise explains;
//   3. a channel's self-normalised sum over the image, sum(u) / sqrt(sum(u^2)) with
//      u = (t - r) / s_ref, is beyond the two-sided normal quantile at beta / (4 channels): a
//      small change everywhere (a light 3% brighter), too small for any one pixel;
//   4. the same sum over one kBiasTile-square tile is beyond the quantile at beta / (4 tiles
//      channels): a change in one region (an object moved by a pixel or two).
// Rules 3 and 4 are self-normalised: for independent zero-mean differences the sum divided by
// the root of the summed squares is N(0, 1) whatever each difference's scale, so they do not
// depend on the variance channel being right, only on the renderer's estimates being unbiased
// and pixels independent (the per-pixel scrambled sampler makes them so). s_ref, the
// reference's noise scaled to the test's samples, only weighs the pixels.
// Measured (tests/unit/compare/statistical_render_test.cpp): the renderer's variance AOV is
// s^2 / n, the error of independent samples, but its Owen-scrambled Sobol samples converge
// faster than that, so real |z| are smaller than N(0, 1) and rules 1 and 2 are conservative
// (no outlier at all in 16 renders at 4 and 16 spp); rules 3 and 4 carry the power. Heavy
// tails at few samples per pixel make rules 1 and 2 approximate too, in the other direction.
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

/// Rule 4's tiles are this many pixels square.
inline constexpr int kBiasTile = 8;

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
    /// Rule 3 per channel: the self-normalised sum over the image, and the limit.
    std::vector<double> biasZ;
    double biasLimit = 0;
    /// Rule 4: the largest tile's summed difference in its own noise, where the tile starts,
    /// and the limit.
    double largestTileZ = 0;
    int largestTileX = 0;
    int largestTileY = 0;
    double tileLimit = 0;
    /// Per channel, sum(t) / sum(r) - 1, to say how big a bias is.
    std::vector<double> relativeBias;
    /// n_r / n_t used for the test's noise (0 if unknown), and where it came from:
    /// "samplesPerPixel", "variance" (estimated from the images) or "none".
    double sampleRatio = 0;
    std::string sampleRatioSource = "none";
    /// Whether the test image's own variance channels were used.
    bool testVariance = false;
    /// Per pixel, rows from the top: the largest |z| divided by the |z| at which the pixel
    /// would be an outlier (above 1 exactly for the outliers); the heat-map's input.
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

}  // namespace versor
