// Writing 8-bit PNG files with libpng, atomically (see atomic_file.h): the tone-mapped
// sRGB previews users look at while a sequence renders.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "renderer/image/image.h"
#include "renderer/image/tone_map.h"

namespace versor {

/// Writes 8-bit pixels (1 = grey, 2 = grey + alpha, 3 = RGB, 4 = RGBA channels, interleaved,
/// rows from the top) as a PNG at `path`, stored as given and tagged sRGB. The file appears
/// complete or not at all; missing parent directories are created. Throws IoError(path, ...)
/// if the sizes do not match the pixels, or libpng or the OS fails.
void writePng(const std::string& path, int width, int height, int channels, std::span<const std::uint8_t> pixels);

/// Writes the colour of `image` tone-mapped to an 8-bit sRGB RGB PNG (see toneMapToSrgb8()).
/// Throws IoError(path, ...) on any failure, including an image without colour channels.
void writePreviewPng(const std::string& path, const Image& image, const ToneMapOptions& options = {});

}  // namespace versor
