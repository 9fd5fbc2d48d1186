// Tone mapping for 8-bit previews: scene-linear radiance -> exposure -> a filmic curve ->
// display-linear [0, 1] -> the exact sRGB OETF -> 8-bit code. Computed in double with one
// documented rounding at the end, so a preview is the same byte for byte on every run.
#pragma once

#include <cstdint>
#include <vector>

#include "renderer/image/image.h"

namespace versor {

/// The curve from exposed scene-linear values to display-linear [0, 1].
enum class ToneCurve {
    /// Krzysztof Narkowicz's fit of the ACES RRT+ODT ("ACES Filmic Tone Mapping Curve",
    /// 2016): f(x) = x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14), clamped to [0, 1],
    /// applied per channel, with no implicit pre-exposure (the 0.6 some ports apply is left to
    /// ToneMapOptions::exposure, e.g. log2(0.6) = -0.737). Rolls highlights off smoothly and
    /// reaches 1 at x ~ 10.
    AcesFitted,
    /// min(max(x, 0), 1): exact values for images already in [0, 1].
    Clamp,
};

/// Options for toneMap() and the preview writer.
struct ToneMapOptions {
    /// Exposure in stops: values are multiplied by 2^exposure before the curve.
    double exposure = 0.0;
    /// The curve applied after exposure.
    ToneCurve curve = ToneCurve::AcesFitted;
};

/// Scene-linear value -> display-linear [0, 1]. Negative values and NaN give 0, +infinity
/// gives 1. The caller guarantees a finite exposure.
double toneMap(double linear, const ToneMapOptions& options);

/// The colour of `image` (see Image::rgbChannels()) tone-mapped and sRGB-encoded to 8 bits:
/// code = floor(255 * oetf(toneMap(v)) + 0.5), as R, G, B bytes per pixel, rows from the top.
/// Throws versor::Error if the image has no colour channels or the exposure is not finite.
std::vector<std::uint8_t> toneMapToSrgb8(const Image& image, const ToneMapOptions& options);

}  // namespace versor
