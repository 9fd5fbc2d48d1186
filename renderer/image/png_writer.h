// Writing 8-bit PNG files with libpng, atomically (see atomic_file.h), from pixels already
// encoded (pictures of renders go through display_image_file.h).
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace versor {

/// Writes 8-bit pixels (1 = grey, 2 = grey + alpha, 3 = RGB, 4 = RGBA channels, interleaved,
/// rows from the top) as a PNG at `path`, stored as given and tagged sRGB. The file appears
/// complete or not at all; missing parent directories are created. Throws IoError(path, ...)
/// if the sizes do not match the pixels, or libpng or the OS fails.
void writePng(const std::string& path, int width, int height, int channels, std::span<const std::uint8_t> pixels);

}  // namespace versor
