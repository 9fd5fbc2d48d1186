#include "renderer/sequence/frame_file_format.h"

#include <fmt/format.h>

#include "renderer/core/file_extension.h"
#include "renderer/image/display_image_file.h"

namespace versor {

bool isPictureFramePath(std::string_view path) { return displayFileFormatOf(path).has_value(); }

std::optional<std::string> frameExtensionProblem(std::string_view path, FrameFormats allowed) {
    const std::string_view extension = fileExtension(path);
    if (lowerCaseFileExtension(path) == ".exr" || (allowed == FrameFormats::Any && isPictureFramePath(path)))
        return std::nullopt;
    const std::string found = extension.empty() ? std::string("no extension") : fmt::format("\"{}\"", extension);
    if (allowed == FrameFormats::ExrOnly)
        return fmt::format("expected a file name ending in .exr (these frames are written as OpenEXR only), found {}",
                           found);
    return fmt::format(
        "expected a file name ending in .exr (scene-linear OpenEXR), .png, .jpg, .jpeg, .tif or .tiff (a picture "
        "through the display view), found {}",
        found);
}

}  // namespace versor
