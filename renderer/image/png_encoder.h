// Encoding 8-bit pixels as PNG bytes in memory, with libpng: the one encoder behind the preview
// files (png_writer.h) and the compare report's embedded thumbnails (compare/thumbnail.h).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace versor {

/// How hard libpng compresses. Previews are rewritten every frame and read once, so speed wins;
/// thumbnails are embedded as base64 in an HTML report that is kept, so size wins.
enum class PngCompression { Fast, Small };

/// PNG bytes of 8-bit pixels (1 = grey, 2 = grey + alpha, 3 = RGB, 4 = RGBA channels,
/// interleaved, rows from the top), stored as given and tagged sRGB. Throws versor::Error if
/// the sizes do not match the pixels or libpng fails.
std::vector<unsigned char> encodePng(int width, int height, int channels, std::span<const std::uint8_t> pixels,
                                     PngCompression compression);

}  // namespace versor
