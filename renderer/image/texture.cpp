#include "renderer/image/texture.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "renderer/core/error.h"

namespace versor {

namespace {

// u mod 1 in [0, 1]; it can round up to exactly 1 for tiny negative u, which the callers
// handle as the periodic boundary it is.
float wrapUnit(float u) { return u - std::floor(u); }

// u mirrored into [0, 1]: period 2, the second half flipped.
float mirrorUnit(float u) {
    const float m = u - 2.0f * std::floor(0.5f * u);  // in [0, 2]
    return m <= 1.0f ? m : 2.0f - m;
}

// Where in [0, 1] coordinate u reads, for a wrap mode: clamping stops a little outside the
// image, which reads the edge texels all the same and keeps texel indices far from overflow.
float wrapCoordinate(float u, TextureWrap wrap) {
    if (!std::isfinite(u)) return 0.0f;
    switch (wrap) {
        case TextureWrap::Repeat: return wrapUnit(u);
        case TextureWrap::Clamp: return std::clamp(u, -1.0f, 2.0f);
        case TextureWrap::Mirror: return mirrorUnit(u);
    }
    return 0.0f;
}

// Texel index i of a row of n as the wrap mode reads it. Repeat gets i in [-1, n] and wraps
// it; the others clamp, which for mirroring is right because the mirror image of texel -1 is
// texel 0 and that of texel n is texel n - 1.
int wrapIndex(int i, int n, TextureWrap wrap) {
    if (wrap == TextureWrap::Repeat) return i < 0 ? i + n : (i >= n ? i - n : i);
    return std::clamp(i, 0, n - 1);
}

Rgba lerp(const Rgba& a, const Rgba& b, float t) { return a * (1.0f - t) + b * t; }

Rgba nearest(const MipLevel& level, float u, float down, const TextureSampling& sampling) {
    const int i =
        wrapIndex(std::min(int(std::floor(u * float(level.width))), level.width - 1), level.width, sampling.wrapU);
    const int j = wrapIndex(std::min(int(std::floor(down * float(level.height))), level.height - 1), level.height,
                            sampling.wrapV);
    return level.texel(i, j);
}

Rgba bilinear(const MipLevel& level, float u, float down, const TextureSampling& sampling) {
    // Continuous texel coordinates whose integer points are texel centres.
    const float s = u * float(level.width) - 0.5f;
    const float t = down * float(level.height) - 0.5f;
    const float s0 = std::floor(s), t0 = std::floor(t);
    const float fs = s - s0, ft = t - t0;
    const int i0 = wrapIndex(int(s0), level.width, sampling.wrapU);
    const int i1 = wrapIndex(int(s0) + 1, level.width, sampling.wrapU);
    const int j0 = wrapIndex(int(t0), level.height, sampling.wrapV);
    const int j1 = wrapIndex(int(t0) + 1, level.height, sampling.wrapV);
    return lerp(lerp(level.texel(i0, j0), level.texel(i1, j0), fs), lerp(level.texel(i0, j1), level.texel(i1, j1), fs),
                ft);
}

// The texels of `given`, which is released on return.
MipLevel fullSizeLevel(Image&& given) {
    const Image image = std::move(given);
    if (image.empty())
        throw Error(fmt::format("a texture needs a non-empty image, got {} x {} with {} channels", image.width(),
                                image.height(), image.channelCount()));
    const std::array<int, 3> rgb = image.rgbChannels();
    const std::optional<int> alpha = image.findChannel("A");
    MipLevel level{image.width(), image.height(), {}};
    level.texels.reserve(std::size_t(level.width) * std::size_t(level.height));
    for (int y = 0; y < level.height; ++y)
        for (int x = 0; x < level.width; ++x)
            level.texels.push_back({image.at(x, y, rgb[0]), image.at(x, y, rgb[1]), image.at(x, y, rgb[2]),
                                    alpha ? image.at(x, y, *alpha) : 1.0f});
    return level;
}

}  // namespace

Texture::Texture(Image image) : m_levels(buildMipPyramid(fullSizeLevel(std::move(image)))) {}

Rgba Texture::lookup(const Vec2f& uv, const TextureSampling& sampling, float footprint) const {
    const float u = wrapCoordinate(uv.x, sampling.wrapU);
    const float down = 1.0f - wrapCoordinate(uv.y, sampling.wrapV);  // from the top edge
    switch (sampling.filter) {
        case TextureFilter::Nearest: return nearest(level(0), u, down, sampling);
        case TextureFilter::Bilinear: return bilinear(level(0), u, down, sampling);
        case TextureFilter::Trilinear: break;
    }
    // The level whose texels are `footprint` wide: level k's are 2^k full-size texels wide.
    const float texels = footprint * std::sqrt(float(width()) * float(height()));
    if (!(texels > 1.0f)) return bilinear(level(0), u, down, sampling);  // also NaN
    const float lod = std::min(std::log2(texels), float(levelCount() - 1));
    const int lower = std::min(int(lod), levelCount() - 1);
    const int upper = std::min(lower + 1, levelCount() - 1);
    const Rgba near = bilinear(level(lower), u, down, sampling);
    if (upper == lower) return near;
    return lerp(near, bilinear(level(upper), u, down, sampling), lod - float(lower));
}

}  // namespace versor
