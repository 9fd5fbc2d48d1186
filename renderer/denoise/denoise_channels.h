// The channels of a denoised Versor frame, and the passage between a frame's Image and the
// denoiser's planes.
//
// A frame rendered to be denoised carries, beside R, G, B and A:
//   halfA.R/G/B, halfB.R/G/B   the means of the pixel's two half-sets of samples (film.h)
//   variance.R/G/B             the variance of the mean of all its samples
//   albedo.R/G/B, normal.X/Y/Z, Z   the features
// and once denoised, R, G, B are the denoised colour and noisy.R/G/B the colour as rendered
// (variance.R/G/B stays that of noisy.R/G/B). Denoising such a frame again reads only the
// halves, the variance and the features, so it gives the same R, G, B. A frame of a sequence
// denoised with its neighbours (temporal_filter.h) also needs the motion AOV, motion.X/Y
// and motionNext.X/Y, and theirs.
#pragma once

#include <string>
#include <vector>

#include "renderer/denoise/denoise_input.h"
#include "renderer/denoise/temporal_filter.h"
#include "renderer/image/image.h"

namespace versor {

/// Every channel the denoiser reads, in the order missingDenoiseChannels lists them.
const std::vector<std::string>& denoiseInputChannels();

/// The channels of denoiseInputChannels() that `image` lacks.
std::vector<std::string> missingDenoiseChannels(const Image& image);

/// The motion AOV's channels, which denoising a frame with its neighbours reads too.
const std::vector<std::string>& motionChannels();

/// The channels of denoiseInputChannels() and motionChannels() that `image` lacks.
std::vector<std::string> missingTemporalChannels(const Image& image);

/// The denoiser's input from `image`, copied on `threads` threads (0: all of the machine's).
/// Throws versor::Error naming the missing channels.
DenoiseInput denoiseInputOf(const Image& image, int threads);

/// The motion AOV of `image`. Throws versor::Error naming the missing channels of
/// missingTemporalChannels(), so that a frame the temporal denoiser cannot use is named whole.
FrameMotion frameMotionOf(const Image& image);

/// `image` with R, G, B replaced by `denoised`, and the colour it had kept as noisy.R/G/B right
/// after A (or after B without A); a denoised frame (hasNoisyColour) keeps its noisy.R/G/B.
/// Copied on `threads` threads (0: all of the machine's).
Image withDenoisedColour(const Image& image, const RgbPlanes& denoised, int threads);

}  // namespace versor
