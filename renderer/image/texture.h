// An RGB texture: an Image's colour looked up at texture coordinates, bilinear or nearest,
// repeating outside [0, 1). There are no mipmaps, so a texture seen small aliases; that is
// accepted for now (camera-ray supersampling averages it out at the cost of noise).
//
// uv convention, as OBJ and OpenGL use it: (0, 0) is the BOTTOM-left corner of the image and
// (1, 1) the top-right, so v = 1 is the top edge of row 0 (images store row 0 at the top).
// Texel (i, j) (column i, row j from the top) has its centre at
//     u = (i + 0.5) / width,   v = 1 - (j + 0.5) / height.
#pragma once

#include <vector>

#include "renderer/image/image.h"
#include "renderer/math/rgb.h"
#include "renderer/math/vec2.h"

namespace versor {

/// How a texture is filtered between texel centres.
enum class TextureFilter {
    /// Interpolates the four nearest texel centres (wrapping across the edges).
    Bilinear,
    /// The texel containing the point.
    Nearest,
};

class Texture {
public:
    /// Copies the colour of `image` (Image::rgbChannels(): R, G, B, or grey replicated).
    /// Throws versor::Error for an empty image or one without colour channels.
    explicit Texture(const Image& image, TextureFilter filter = TextureFilter::Bilinear);

    /// Texels per row.
    int width() const { return m_width; }
    /// Rows of texels.
    int height() const { return m_height; }
    /// The filter lookup() applies.
    TextureFilter filter() const { return m_filter; }

    /// The colour at `uv`, repeating with period 1 in u and v. A non-finite coordinate is
    /// taken as 0 so that a degenerate uv gives a texel, never a NaN or a crash.
    Rgb lookup(const Vec2f& uv) const;

    /// Texel (i, j): column i from the left, row j from the TOP, both in range.
    const Rgb& texel(int i, int j) const { return m_texels[std::size_t(j) * std::size_t(m_width) + std::size_t(i)]; }

private:
    int m_width = 0;
    int m_height = 0;
    TextureFilter m_filter;
    std::vector<Rgb> m_texels;  // row 0 at the top, as in the image
};

}  // namespace versor
