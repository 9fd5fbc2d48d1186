// readImage: the checks of the path here, the decoding in the OpenImageIO module, loaded on
// the first image read (oiio_plugin_loader.h).
#include "renderer/image/image_reader.h"

#include <algorithm>

#include "renderer/core/error.h"
#include "renderer/core/input_file.h"
#include "renderer/image/exr_header_scan.h"
#include "renderer/image/oiio_plugin_loader.h"

namespace versor {

Image readImage(const std::string& path, const ImageReadOptions& options) {
    // Refused here, before OpenImageIO sees it: it reads /dev/urandom or a FIFO forever.
    requireRegularFile(path);
    // OpenImageIO reads EXR headers through OpenEXR, which would allocate what they declare.
    if (std::string problem = exrHeaderSizeProblem(path); !problem.empty()) throw IoError(path, problem);

    const OiioPluginApi* plugin = nullptr;
    try {
        plugin = &oiioPlugin();
    } catch (const Error& e) {
        throw IoError(path, e.what());
    }
    OiioDecodedImage decoded;
    plugin->readImage(path, options.encoding, decoded);
    if (!decoded.ok) throw IoError(path, decoded.error);
    Image image;
    try {
        image = Image(decoded.width, decoded.height, std::move(decoded.channelNames));
    } catch (const Error& e) {
        throw IoError(path, e.what());
    }
    std::copy(decoded.pixels.begin(), decoded.pixels.end(), image.data().begin());
    return image;
}

}  // namespace versor
