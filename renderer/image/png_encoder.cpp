#include "renderer/image/png_encoder.h"

#include <cstring>
#include <string>

#include <fmt/format.h>
#include <png.h>

#include "renderer/core/error.h"

namespace versor {

// libpng's simplified writer: 8-bit data without PNG_IMAGE_FLAG_COLORSPACE_NOT_sRGB is written
// with an sRGB chunk, straight (non-premultiplied) alpha, and no other ancillary chunks; it
// reports errors through image.message instead of longjmp, so nothing here needs setjmp.
std::vector<unsigned char> encodePng(int width, int height, int channels, std::span<const std::uint8_t> pixels,
                                     PngCompression compression) {
    if (width <= 0 || height <= 0 || channels < 1 || channels > 4)
        throw Error(
            fmt::format("a PNG needs a positive size and 1 to 4 channels, got {} x {} x {}", width, height, channels));
    if (pixels.size() != std::size_t(width) * std::size_t(height) * std::size_t(channels))
        throw Error(
            fmt::format("{} bytes given for {} x {} pixels of {} channels", pixels.size(), width, height, channels));
    static constexpr png_uint_32 kFormats[] = {PNG_FORMAT_GRAY, PNG_FORMAT_GA, PNG_FORMAT_RGB, PNG_FORMAT_RGBA};
    png_image image;
    std::memset(&image, 0, sizeof image);
    image.version = PNG_IMAGE_VERSION;
    image.width = png_uint_32(width);
    image.height = png_uint_32(height);
    image.format = kFormats[channels - 1];
    image.flags = compression == PngCompression::Fast ? PNG_IMAGE_FLAG_FAST : 0;
    std::vector<unsigned char> encoded(PNG_IMAGE_PNG_SIZE_MAX(image));
    png_alloc_size_t size = encoded.size();
    const int ok = png_image_write_to_memory(&image, encoded.data(), &size, 0, pixels.data(), 0, nullptr);
    const std::string message = image.message;
    png_image_free(&image);
    if (!ok) throw Error(fmt::format("cannot encode PNG: {}", message.empty() ? "libpng failed" : message));
    encoded.resize(size);
    return encoded;
}

}  // namespace versor
