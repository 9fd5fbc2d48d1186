#include "renderer/image/tone_map.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

#include "renderer/core/error.h"
#include "renderer/image/srgb.h"

namespace versor {

namespace {

double acesFitted(double x) {
    constexpr double a = 2.51, b = 0.03, c = 2.43, d = 0.59, e = 0.14;
    return std::clamp(x * (a * x + b) / (x * (c * x + d) + e), 0.0, 1.0);
}

}  // namespace

double toneMap(double linear, const ToneMapOptions& options) {
    if (!(linear > 0.0)) return 0.0;  // negative, zero and NaN
    if (std::isinf(linear)) return 1.0;
    const double x = linear * std::exp2(options.exposure);
    switch (options.curve) {
        case ToneCurve::AcesFitted: return std::isinf(x) ? 1.0 : acesFitted(x);
        case ToneCurve::Clamp: return std::min(x, 1.0);
    }
    return 0.0;
}

std::vector<std::uint8_t> toneMapToSrgb8(const Image& image, const ToneMapOptions& options) {
    if (!std::isfinite(options.exposure))
        throw Error(fmt::format("tone-mapping exposure must be finite, got {}", options.exposure));
    const std::array<int, 3> rgb = image.rgbChannels();
    std::vector<std::uint8_t> codes;
    codes.reserve(std::size_t(image.width()) * std::size_t(image.height()) * 3);
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            for (const int c : rgb) codes.push_back(linearToSrgb8(toneMap(image.at(x, y, c), options)));
    return codes;
}

}  // namespace versor
