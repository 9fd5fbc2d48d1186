// Thresholds and verdicts in the manner of OpenImageIO's idiff: a value fails when its
// difference is above an absolute threshold AND above a relative one (relative to the mean of
// the two values' magnitudes); a pixel fails when any of its channels does; a channel set fails
// when more pixels fail than a share allows, or when one difference is above a hard limit. The
// same for warnings. Where Versor differs from idiff 2.4, and why:
//   - idiff checks nothing else once the failing pixels are within --allowfailures (0 by
//     default), so with no failing pixel a --warn, --warnpercent or --hardwarn that is exceeded
//     is silently a pass. Here warnings are always judged: a warning threshold that is exceeded
//     gives a warning.
//   - A value that is NaN or infinite in one image and finite in the other (or NaN against an
//     infinity) is a failing pixel and an infinite error; idiff only records it as the maximum.
//   - Optional limits on relative MSE, the noise-robust global error of HDR renders.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "renderer/compare/image_metrics.h"
#include "renderer/image/image.h"

namespace versor {

/// The outcome of a comparison, in increasing order of severity; the values are idiff's exit
/// statuses.
enum class Verdict { Match = 0, Warning = 1, Failure = 2 };

/// "match", "warning", "failure".
std::string_view verdictName(Verdict verdict);

/// Every limit of a comparison; the defaults are idiff's.
struct Thresholds {
    /// A value fails above this absolute difference (idiff -fail)...
    double fail = 1e-6;
    /// ...and above this share of the mean of the two magnitudes (idiff -failrelative).
    double failRelative = 0;
    /// The share of pixels, in percent, that may fail (idiff -failpercent).
    double failPercent = 0;
    /// Any one difference above this fails, however few pixels fail (idiff -hardfail).
    double hardFail = std::numeric_limits<double>::infinity();
    /// Up to this many failing pixels always pass, by any amount (idiff -allowfailures).
    std::uint64_t allowFailures = 0;
    /// The same four for warnings (idiff -warn, -warnrelative, -warnpercent, -hardwarn).
    double warn = 1e-6;
    double warnRelative = 0;
    double warnPercent = 0;
    double hardWarn = std::numeric_limits<double>::infinity();
    /// Fail or warn when the relative MSE of the set is above these (no idiff equivalent).
    std::optional<double> failRelativeMse;
    std::optional<double> warnRelativeMse;
};

/// Pixels over the fail and warn thresholds of one channel set.
struct ThresholdCounts {
    std::uint64_t pixels = 0;
    std::uint64_t failPixels = 0;
    std::uint64_t warnPixels = 0;
};

/// Why a set is not a match: the metric and a sentence for people.
struct Finding {
    Verdict verdict = Verdict::Match;
    /// "fail", "hard-fail", "warn", "hard-warn", "fail-relmse", "warn-relmse", "statistical".
    std::string metric;
    /// e.g. "12 pixels (0.52%) over the fail threshold 0.001, 0% allowed".
    std::string text;
};

/// The verdict of one channel set and every reason for it (empty for a match).
struct SetVerdict {
    Verdict verdict = Verdict::Match;
    std::vector<Finding> findings;
};

/// The largest |test - ref| a value may have before it counts as over: max(absolute,
/// relative * (|test| + |ref|) / 2). A value is over exactly when its difference is above this.
double allowedDifference(float test, float reference, double absolute, double relative);

/// Counts the pixels of which at least one channel is over the fail (warn) thresholds.
/// Channels are indices into each image; the images are the same size (the caller's invariant).
ThresholdCounts countOverThresholds(const Image& test, const Image& reference, std::span<const int> testChannels,
                                    std::span<const int> referenceChannels, const Thresholds& thresholds);

/// Per pixel, rows from the top: the largest over the channels of |test - ref| divided by its
/// allowedDifference() (above 1 exactly where the pixel is over; 0 for no difference; +inf for
/// a non-finite mismatch or any difference against a zero allowance). The heat-map's input.
std::vector<float> differenceRatios(const Image& test, const Image& reference, std::span<const int> testChannels,
                                    std::span<const int> referenceChannels, double absolute, double relative);

/// Judges one set from its metrics and counts (rules in the file comment).
SetVerdict judgeThresholds(const ImageMetrics& metrics, const ThresholdCounts& counts, const Thresholds& thresholds);

}  // namespace versor
