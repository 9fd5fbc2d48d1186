// Small PNG images for the HTML report: a render box-filtered down to thumbnail size, then
// through the default display view (display_transform.h) and PNG-encoded in memory (png_encoder.h); and base64 for
// embedding PNG bytes in a data URI, so the report is one self-contained file.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "renderer/image/image.h"

namespace versor {

/// The longest side of the report's thumbnails, in pixels.
inline constexpr int kThumbnailSide = 256;

/// The colour of `image` (Image::rgbChannels(): R, G, B or a grey channel) averaged over
/// blocks so that its longer side is at most `maxSide`, as an R, G, B image.
Image shrinkColour(const Image& image, int maxSide);

/// A PNG thumbnail, through the default (filmic) display view, of `image`'s colour. Throws versor::Error if it has
/// none.
std::vector<unsigned char> colourThumbnailPng(const Image& image, int maxSide = kThumbnailSide);

/// Standard base64 (RFC 4648, with '=' padding).
std::string base64(std::span<const unsigned char> bytes);

}  // namespace versor
