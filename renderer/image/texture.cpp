#include "renderer/image/texture.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

#include "renderer/core/error.h"

namespace versor {

namespace {

// u mod 1 in [0, 1]; it can round up to exactly 1 for tiny negative u, which the callers
// handle as the periodic boundary it is.
float wrapUnit(float u) {
    if (!std::isfinite(u)) return 0.0f;
    return u - std::floor(u);
}

int wrapIndex(int i, int n) { return i < 0 ? i + n : (i >= n ? i - n : i); }

Rgb lerp(const Rgb& a, const Rgb& b, float t) { return a * (1.0f - t) + b * t; }

}  // namespace

Texture::Texture(const Image& image, TextureFilter filter)
    : m_width(image.width()), m_height(image.height()), m_filter(filter) {
    if (image.empty())
        throw Error(fmt::format("a texture needs a non-empty image, got {} x {} with {} channels", image.width(),
                                image.height(), image.channelCount()));
    const std::array<int, 3> rgb = image.rgbChannels();
    m_texels.reserve(std::size_t(m_width) * std::size_t(m_height));
    for (int y = 0; y < m_height; ++y)
        for (int x = 0; x < m_width; ++x)
            m_texels.emplace_back(image.at(x, y, rgb[0]), image.at(x, y, rgb[1]), image.at(x, y, rgb[2]));
}

Rgb Texture::lookup(const Vec2f& uv) const {
    const float u = wrapUnit(uv.x);
    const float down = 1.0f - wrapUnit(uv.y);  // distance from the top edge, in [0, 1]
    if (m_filter == TextureFilter::Nearest) {
        const int i = std::min(int(u * float(m_width)), m_width - 1);
        const int j = std::min(int(down * float(m_height)), m_height - 1);
        return texel(i, j);
    }
    // Continuous texel coordinates whose integer points are texel centres.
    const float s = u * float(m_width) - 0.5f;
    const float t = down * float(m_height) - 0.5f;
    const float s0 = std::floor(s), t0 = std::floor(t);
    const float fs = s - s0, ft = t - t0;
    const int i0 = wrapIndex(int(s0), m_width), i1 = wrapIndex(int(s0) + 1, m_width);
    const int j0 = wrapIndex(int(t0), m_height), j1 = wrapIndex(int(t0) + 1, m_height);
    return lerp(lerp(texel(i0, j0), texel(i1, j0), fs), lerp(texel(i0, j1), texel(i1, j1), fs), ft);
}

}  // namespace versor
