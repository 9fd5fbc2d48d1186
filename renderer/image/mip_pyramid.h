// A texture's mip pyramid: the full-size image and successively halved copies of it down to
// 1 x 1, each texel the box-filtered average of the area it covers in the level above. Sizes
// need not be powers of two: a level of n texels becomes max(1, floor(n / 2)), and each new
// texel averages the n / m source texels under it, weighting the ones it covers in part by the
// part it covers (an exact area average; a 5-texel row halves to 2 texels of 2.5 each).
#pragma once

#include <cstddef>
#include <vector>

#include "renderer/math/rgb.h"

namespace versor {

/// Four channels of a texel: colour and alpha (straight, as the file stores it).
struct Rgba {
    float r = 0, g = 0, b = 0, a = 1;

    Rgb rgb() const { return {r, g, b}; }
    /// Channel c: 0 R, 1 G, 2 B, 3 A (in range).
    float operator[](int c) const { return c == 0 ? r : c == 1 ? g : c == 2 ? b : a; }

    friend Rgba operator+(const Rgba& x, const Rgba& y) { return {x.r + y.r, x.g + y.g, x.b + y.b, x.a + y.a}; }
    friend Rgba operator*(const Rgba& x, float s) { return {x.r * s, x.g * s, x.b * s, x.a * s}; }
    friend bool operator==(const Rgba&, const Rgba&) = default;
};

/// One level of the pyramid: width x height texels, row 0 at the top.
struct MipLevel {
    int width = 0;
    int height = 0;
    std::vector<Rgba> texels;

    /// Texel (i, j): column i from the left, row j from the TOP, both in range.
    const Rgba& texel(int i, int j) const { return texels[std::size_t(j) * std::size_t(width) + std::size_t(i)]; }
};

/// The pyramid whose first level is `full` (at least 1 x 1, width * height texels): every level
/// down to 1 x 1, halved in each direction that is still longer than 1.
std::vector<MipLevel> buildMipPyramid(MipLevel full);

}  // namespace versor
