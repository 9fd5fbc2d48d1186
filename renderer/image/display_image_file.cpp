#include "renderer/image/display_image_file.h"

#include <exception>
#include <vector>

#include "renderer/core/error.h"
#include "renderer/core/file_extension.h"
#include "renderer/image/atomic_file.h"
#include "renderer/image/oiio_plugin_loader.h"
#include "renderer/image/png_encoder.h"

namespace versor {

namespace {

std::vector<unsigned char> encode(DisplayFileFormat format, const Image& image, const DisplayOptions& options) {
    const DisplayAlpha alpha = format == DisplayFileFormat::Jpeg ? DisplayAlpha::Drop : DisplayAlpha::Keep;
    const DisplayPixels display = toDisplay(image, options, alpha);
    if (format == DisplayFileFormat::Png)
        return encodePng(display.width, display.height, display.channels, displayCodes8(display.values),
                         PngCompression::Fast);
    OiioEncodeRequest request;
    request.format = format == DisplayFileFormat::Jpeg ? "jpeg" : "tiff";
    request.width = display.width;
    request.height = display.height;
    request.channels = display.channels;
    if (format == DisplayFileFormat::Jpeg)
        request.codes8 = displayCodes8(display.values);
    else
        request.codes16 = displayCodes16(display.values);
    OiioEncodedImage encoded;
    oiioPlugin().encodeImage(request, encoded);
    if (!encoded.ok) throw Error(encoded.error);
    return std::move(encoded.bytes);
}

}  // namespace

std::optional<DisplayFileFormat> displayFileFormatOf(std::string_view path) {
    const std::string extension = lowerCaseFileExtension(path);
    if (extension == ".png") return DisplayFileFormat::Png;
    if (extension == ".jpg" || extension == ".jpeg") return DisplayFileFormat::Jpeg;
    if (extension == ".tif" || extension == ".tiff") return DisplayFileFormat::Tiff;
    return std::nullopt;
}

void writeDisplayImage(const std::string& path, DisplayFileFormat format, const Image& image,
                       const DisplayOptions& options) {
    writeDisplayImageUncommitted(path, format, image, options)->commit();
}

std::unique_ptr<AtomicFile> writeDisplayImageUncommitted(const std::string& path, DisplayFileFormat format,
                                                         const Image& image, const DisplayOptions& options) {
    if (image.empty()) throw IoError(path, "cannot write a picture of an empty image");
    // Encoded in memory (a picture is small next to the render) so that the bytes reach the
    // disk only through AtomicFile.
    std::vector<unsigned char> bytes;
    try {
        bytes = encode(format, image, options);
    } catch (const std::exception& e) {
        throw IoError(path, e.what());
    }
    return atomicFileHolding(path, bytes.data(), bytes.size());
}

}  // namespace versor
