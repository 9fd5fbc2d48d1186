#include "renderer/sequence/frame_file_format.h"

#include <algorithm>
#include <cctype>

#include <fmt/format.h>

#include "renderer/image/display_image_file.h"

namespace versor {

namespace {

std::string_view extensionOf(std::string_view path) {
    const std::size_t slash = path.rfind('/');
    const std::string_view name = slash == std::string_view::npos ? path : path.substr(slash + 1);
    const std::size_t dot = name.rfind('.');
    return dot == std::string_view::npos || dot == 0 ? std::string_view{} : name.substr(dot);
}

bool isExr(std::string_view extension) {
    constexpr std::string_view kExr = ".exr";
    return std::equal(extension.begin(), extension.end(), kExr.begin(), kExr.end(),
                      [](char a, char b) { return std::tolower(static_cast<unsigned char>(a)) == b; });
}

}  // namespace

bool isPictureFramePath(std::string_view path) { return displayFileFormatOf(path).has_value(); }

std::optional<std::string> frameExtensionProblem(std::string_view path, FrameFormats allowed) {
    const std::string_view extension = extensionOf(path);
    if (isExr(extension) || (allowed == FrameFormats::Any && isPictureFramePath(path))) return std::nullopt;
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
