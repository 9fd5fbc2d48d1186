#include "renderer/image/png_writer.h"

#include <exception>
#include <memory>
#include <vector>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include "renderer/core/error.h"
#include "renderer/image/atomic_file.h"

namespace versor {

namespace {

// Encodes into memory (an 8-bit preview is small) so that the bytes reach the disk only through
// AtomicFile.
std::vector<unsigned char> encodePng(const std::string& path, int width, int height, int channels,
                                     std::span<const std::uint8_t> pixels) {
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create("png");
    if (!out) throw IoError(path, fmt::format("OpenImageIO cannot write PNG: {}", OIIO::geterror()));
    OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:ColorSpace", "sRGB");
    // The bytes are final: no premultiplication undone, no dithering.
    spec.attribute("oiio:UnassociatedAlpha", 1);
    std::vector<unsigned char> encoded;
    OIIO::Filesystem::IOVecOutput memory(encoded);
    const bool ok = out->set_ioproxy(&memory) && out->open(path, spec, OIIO::ImageOutput::Create) &&
                    out->write_image(OIIO::TypeDesc::UINT8, pixels.data()) && out->close();
    if (!ok) throw IoError(path, fmt::format("cannot encode PNG: {}", out->geterror()));
    return encoded;
}

}  // namespace

void writePng(const std::string& path, int width, int height, int channels,
              std::span<const std::uint8_t> pixels) {
    if (width <= 0 || height <= 0 || channels < 1 || channels > 4)
        throw IoError(path, fmt::format("a PNG needs a positive size and 1 to 4 channels, got {} x {} x {}",
                                        width, height, channels));
    if (pixels.size() != std::size_t(width) * std::size_t(height) * std::size_t(channels))
        throw IoError(path, fmt::format("{} bytes given for {} x {} pixels of {} channels", pixels.size(),
                                        width, height, channels));
    try {
        const std::vector<unsigned char> encoded = encodePng(path, width, height, channels, pixels);
        AtomicFile file(path);
        file.write(encoded.data(), encoded.size());
        file.commit();
    } catch (const Error&) {
        throw;
    } catch (const std::exception& e) {
        throw IoError(path, e.what());
    }
}

void writePreviewPng(const std::string& path, const Image& image, const ToneMapOptions& options) {
    if (image.empty()) throw IoError(path, "cannot write a preview of an empty image");
    std::vector<std::uint8_t> codes;
    try {
        codes = toneMapToSrgb8(image, options);
    } catch (const Error& e) {
        throw IoError(path, e.what());
    }
    writePng(path, image.width(), image.height(), 3, codes);
}

}  // namespace versor
