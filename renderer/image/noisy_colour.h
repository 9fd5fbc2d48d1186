// Where a denoised frame keeps the colour it rendered (renderer/denoise/denoise_channels.h):
// named once, for the denoiser that writes it and for `versor compare --statistical`, which
// judges it (its variance is variance.R/G/B; the denoised R, G, B have none of their own).
#pragma once

#include <algorithm>
#include <array>
#include <string>
#include <string_view>

#include "renderer/image/image.h"

namespace versor {

/// The layer and its channels.
inline constexpr std::string_view kNoisyColourLayer = "noisy";
inline constexpr std::array<std::string_view, 3> kNoisyColourChannels = {"noisy.R", "noisy.G", "noisy.B"};

/// Whether `image` is a denoised frame: it has noisy.R, noisy.G and noisy.B.
inline bool hasNoisyColour(const Image& image) {
    return std::all_of(kNoisyColourChannels.begin(), kNoisyColourChannels.end(),
                       [&](std::string_view name) { return image.findChannel(name).has_value(); });
}

}  // namespace versor
