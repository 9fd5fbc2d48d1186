// Error metrics between a test image and a reference, as renderer regression suites use them:
// mean absolute error, RMSE, PSNR, relative MSE (the noise-robust error for HDR renders, which
// weighs each difference by the reference's own brightness) and the largest difference with
// where it is, over a chosen set of channels. MAE, RMSE, PSNR and the maximum are defined as
// OpenImageIO's idiff defines them, so the figures agree with `idiff` on the same channels.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "renderer/image/image.h"

namespace versor {

/// The metrics of one comparison (every value over all pixels and the chosen channels).
struct ImageMetrics {
    /// mean over every value of |test - ref| (idiff's "Mean error").
    double meanAbsoluteError = 0;
    /// sqrt(mean of (test - ref)^2) (idiff's "RMS error").
    double rootMeanSquareError = 0;
    /// 20 log10(peak / RMSE), peak = max(1, the largest |value| of either image over the
    /// channels), as idiff computes it (1 for any image within [0, 1]); infinite for identical
    /// images.
    double psnr = 0;
    /// mean of (test - ref)^2 / (ref^2 + kRelativeMseEpsilon).
    double relativeMse = 0;
    /// The largest |test - ref|; infinite if one image has a NaN or infinity where the other
    /// has a finite value (or a NaN against an infinity). NaN against NaN and an infinity
    /// against the same infinity are no difference, as in idiff.
    double maxAbsoluteError = 0;
    /// Where the largest difference is (the first such value in row-major, channel order).
    int maxX = 0;
    int maxY = 0;
    std::string maxChannel;
    /// mean(test) / mean(reference) - 1: a brightness bias, which noise averages out.
    double meanRelativeBias = 0;
    /// Values where one image is finite and the other is not (or NaN against infinity). They
    /// are left out of the sums above, and count as failing pixels.
    std::uint64_t nonFiniteMismatches = 0;
};

/// Keeps relative MSE finite on black reference pixels; 0.01 as in the standard definition
/// (Rousselle et al.), so differences on values well below 0.1 count as absolute.
inline constexpr double kRelativeMseEpsilon = 1e-2;

/// Whether a pair of values is a non-finite mismatch (see ImageMetrics::nonFiniteMismatches).
bool isNonFiniteMismatch(float test, float reference);

/// Whether a pair of values is the same non-finite value (NaN and NaN, +inf and +inf, ...),
/// which every metric treats as no difference.
bool isSameNonFinite(float test, float reference);

/// The indices of `channels` in `image`; throws versor::Error naming the missing one.
std::vector<int> channelIndices(const Image& image, std::span<const std::string> channels);

/// The metrics of `test` against `reference` over `channels` (names, e.g. R, G, B). Throws
/// versor::Error if the sizes differ or a channel is missing from either.
ImageMetrics compareImages(const Image& test, const Image& reference, std::span<const std::string> channels);

}  // namespace versor
