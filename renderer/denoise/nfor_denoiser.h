// The denoiser: NFOR, "Nonlinearly Weighted First-order Regression for Denoising Monte Carlo
// Renderings" (Bitterli, Rousselle, Moon, Iglesias-Guitian, Adler, Mitchell, Jarosz and Novak,
// 2016), as Versor computes it. Tungsten's public re-implementation was read for the method; the
// code and the changes below are ours.
//
// The frame's samples are split into two halves (A and B, independent estimates of each pixel).
// 1. Each half is filtered by first-order regressions on the features (window_regression.h)
//    whose weights come from the OTHER half (patch_distance.h): weights computed from the half
//    they filter would favour pixels whose noise happens to agree, a bias cross-filtering
//    avoids. Each is filtered at two bandwidths, k = 0.5 (sharper) and k = 1 (smoother), the
//    weight of a window pixel at patch distance D being exp(-max(D, 0) / k^2).
// 2. Each bandwidth's error is estimated per pixel from the halves (NFOR's section 5.3): the
//    filtered A against the unfiltered B (independent of it), less B's own variance, and
//    likewise for B, less the variance that remains between the two filtered halves; the
//    estimate is averaged over a (2 kSelectionRadius + 1)^2 box (NFOR filters it with
//    non-local means), each pixel takes the bandwidth of smaller error per channel, and that
//    choice is averaged over the same box, so that it changes smoothly.
// 3. The result is the mean of the two filtered halves at the chosen bandwidth.
// What differs from NFOR, to be fast (denoise_settings.h has the parameters, benchmarks/README.md
// the figures):
//  - regressions are centred on a grid of every centreStride-th pixel instead of on every pixel;
//    a pixel the windows that hold it give less weight than a centre gives itself (1) gets a
//    regression of its own, so none is left to one poorly matching fit;
//  - the features are used as the film writes them, without NFOR's prefilter (Versor keeps no
//    halves of them): they are sharp at the first hit, and noisy only under depth of field
//    and motion blur, where the denoiser then keeps more of the noise;
//  - there is no second pass (NFOR's section 5.4).
// Deterministic: the same input gives the same bits at any thread count (tiles that write the
// same pixels run one after another, in a fixed order).
#pragma once

#include <cstdint>
#include <string_view>

#include "renderer/denoise/denoise_input.h"
#include "renderer/denoise/denoise_settings.h"

namespace versor {

/// What a denoised frame's header names its denoiser (versor:denoiser).
inline constexpr std::string_view kDenoiserName = "NFOR";

/// The most memory denoising a frame holds at once, per pixel, its input planes included: 37
/// float planes, counted from the code. During the second half's regressions: the input's 16,
/// the guide's 6 (and their border), the first half's 6 filtered planes, the 6 sums and 2
/// weights of the second. At the choice of bandwidths fewer: the input, the four filtered
/// halves (becoming the result) and 5 planes of scratch.
inline constexpr std::uint64_t kDenoiserBytesPerPixel = 37 * sizeof(float);

/// The radius of the box that smooths the error estimates and the bandwidth choice (and
/// DenoisedColour::variance).
inline constexpr int kSelectionRadius = 4;

/// A denoised colour and how much of its noise the denoiser left.
struct DenoisedColour {
    RgbPlanes colour;
    /// Per pixel and channel, the variance of `colour` that remains from the samples' noise: a
    /// quarter of the squared difference of the two filtered halves it is the mean of, averaged
    /// over the (2 kSelectionRadius + 1)^2 box. What changes from one rendering to another
    /// (another seed, the next frame), not the bias that a rendering keeps.
    RgbPlanes variance;
};

/// denoiseFrame()'s colour, and its remaining variance.
DenoisedColour denoiseFrameWithError(const DenoiseInput& input, const DenoiseSettings& settings = {});

/// The denoised R, G, B planes of `input`. Throws versor::Error for planes of the wrong size or
/// more features than kMaxDenoiseFeatures.
RgbPlanes denoiseFrame(const DenoiseInput& input, const DenoiseSettings& settings = {});

}  // namespace versor
