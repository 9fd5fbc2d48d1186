#include "renderer/sequence/frame_file_format.h"

#include <algorithm>
#include <cctype>

#include <fmt/format.h>

namespace versor {

std::optional<std::string> frameExtensionProblem(std::string_view path) {
    const std::size_t slash = path.rfind('/');
    const std::string_view name = slash == std::string_view::npos ? path : path.substr(slash + 1);
    const std::size_t dot = name.rfind('.');
    const std::string_view extension =
        dot == std::string_view::npos || dot == 0 ? std::string_view{} : name.substr(dot);
    const bool isExr = std::equal(extension.begin(), extension.end(), kFrameExtension.begin(), kFrameExtension.end(),
                                  [](char a, char b) { return std::tolower(static_cast<unsigned char>(a)) == b; });
    if (isExr) return std::nullopt;
    return fmt::format(
        "expected a file name ending in {} (frames are written as OpenEXR only; for a tone-mapped PNG "
        "beside each frame, set \"preview\": true in the scene's \"output\"), found {}",
        kFrameExtension, extension.empty() ? std::string("no extension") : fmt::format("\"{}\"", extension));
}

}  // namespace versor
