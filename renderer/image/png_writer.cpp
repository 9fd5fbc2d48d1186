#include "renderer/image/png_writer.h"

#include <exception>
#include <vector>

#include "renderer/core/error.h"
#include "renderer/image/atomic_file.h"
#include "renderer/image/png_encoder.h"

namespace versor {

void writePng(const std::string& path, int width, int height, int channels, std::span<const std::uint8_t> pixels) {
    // Encoded in memory (an 8-bit preview is small) so that the bytes reach the disk only
    // through AtomicFile.
    std::vector<unsigned char> encoded;
    try {
        encoded = encodePng(width, height, channels, pixels, PngCompression::Fast);
    } catch (const std::exception& e) {
        throw IoError(path, e.what());
    }
    atomicFileHolding(path, encoded.data(), encoded.size())->commit();
}

}  // namespace versor
