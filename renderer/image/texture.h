// A texture: an Image's four channels (colour and alpha) with a mip pyramid built once, looked up
// at texture coordinates with wrap modes, a filter, and a footprint that picks the mip level.
// The values are stored as given: decoding sRGB colour is the reader's job (readImage with the
// encoding the material's use asks for), so a data map (roughness, normals) keeps its numbers.
//
// uv convention, as OBJ and OpenGL use it: (0, 0) is the BOTTOM-left corner of the image and
// (1, 1) the top-right, so v = 1 is the top edge of row 0 (images store row 0 at the top).
// Texel (i, j) (column i, row j from the top) has its centre at
//     u = (i + 0.5) / width,   v = 1 - (j + 0.5) / height.
#pragma once

#include <vector>

#include "renderer/image/image.h"
#include "renderer/image/mip_pyramid.h"
#include "renderer/math/rgb.h"
#include "renderer/math/vec2.h"

namespace versor {

/// How a texture is filtered.
enum class TextureFilter {
    /// Bilinear in the two mip levels the footprint falls between, blended (the default).
    Trilinear,
    /// Interpolates the four nearest texel centres of the full-size image; no mipmaps.
    Bilinear,
    /// The texel of the full-size image containing the point; no mipmaps.
    Nearest,
};

/// What a lookup outside [0, 1) reads.
enum class TextureWrap {
    /// The image tiles the plane with period 1 (the default).
    Repeat,
    /// The edge texels extend outwards.
    Clamp,
    /// The image tiles the plane flipped in every other period, so edges meet their mirror.
    Mirror,
};

/// How to look a texture up: the wrap mode along u and along v (glTF's wrapS and wrapT), and
/// the filter.
struct TextureSampling {
    TextureWrap wrapU = TextureWrap::Repeat;
    TextureWrap wrapV = TextureWrap::Repeat;
    TextureFilter filter = TextureFilter::Trilinear;
};

class Texture {
public:
    /// Copies `image`'s colour (Image::rgbChannels(): R, G, B, or grey replicated) and its "A"
    /// channel (1 where there is none), and builds the mip pyramid (mip_pyramid.h). Throws
    /// versor::Error for an empty image or one without colour channels. Taken by value and
    /// released before the pyramid is built: given a temporary (readImage's), the image and
    /// the pyramid are never in memory together.
    explicit Texture(Image image);

    /// Texels per row of the full-size image.
    int width() const { return level(0).width; }
    /// Rows of texels of the full-size image.
    int height() const { return level(0).height; }
    /// Mip levels, the full-size image included; the last is 1 x 1.
    int levelCount() const { return static_cast<int>(m_levels.size()); }
    /// Mip level `k` (0 the full-size image), in range.
    const MipLevel& level(int k) const { return m_levels[static_cast<std::size_t>(k)]; }

    /// The four channels at `uv` as `sampling` says. `footprint` is the width, in uv units, of
    /// the surface patch the lookup stands for (0 for a point): trilinear filtering reads the
    /// level whose texels are that wide, log2(footprint * sqrt(width * height)), clamped to the
    /// pyramid; below one texel it is the full-size image, bilinear. A non-finite coordinate is
    /// taken as 0 so that a degenerate uv gives a texel, never a NaN or a crash; so is a
    /// non-finite or negative footprint.
    Rgba lookup(const Vec2f& uv, const TextureSampling& sampling = {}, float footprint = 0.0f) const;

    /// The colour (R, G, B) at `uv`, as lookup().
    Rgb lookupRgb(const Vec2f& uv, const TextureSampling& sampling = {}, float footprint = 0.0f) const {
        return lookup(uv, sampling, footprint).rgb();
    }

private:
    std::vector<MipLevel> m_levels;
};

}  // namespace versor
