// Error metrics between a test image and a reference, as renderer regression suites use them:
// mean absolute error, RMSE, PSNR, relative MSE (the noise-robust error for HDR renders, which
// weighs each difference by the reference's own brightness) and the largest difference, over a
// chosen set of channels.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "renderer/image/image.h"

namespace versor {

/// The metrics of one comparison (every value over all pixels and the chosen channels).
struct ImageMetrics {
    double meanAbsoluteError = 0;
    double rootMeanSquareError = 0;
    /// 10 log10(peak^2 / MSE) with peak 1 (infinite for identical images).
    double psnr = 0;
    /// mean of (test - ref)^2 / (ref^2 + kRelativeMseEpsilon).
    double relativeMse = 0;
    double maxAbsoluteError = 0;
    /// mean(test) / mean(reference) - 1: a brightness bias, which noise averages out.
    double meanRelativeBias = 0;
};

/// Keeps relative MSE finite on black reference pixels; 0.01 as in the standard definition
/// (Rousselle et al.), so differences on values well below 0.1 count as absolute.
inline constexpr double kRelativeMseEpsilon = 1e-2;

/// The metrics of `test` against `reference` over `channels` (names, e.g. R, G, B). Throws
/// versor::Error if the sizes differ or a channel is missing from either.
ImageMetrics compareImages(const Image& test, const Image& reference, std::span<const std::string> channels);

}  // namespace versor
