// A path's file-name extension, which decides what Versor writes there (frames, pictures): one
// reading of it, so that every place agrees on what "out.tar.PNG" or ".hidden" names.
#pragma once

#include <algorithm>
#include <cctype>
#include <string>
#include <string_view>

namespace versor {

/// The extension of the path's file name as written, dot included (".PNG" of "a/out.PNG"):
/// from its last dot; empty when the name has no dot or only a leading one (".hidden").
inline std::string_view fileExtension(std::string_view path) {
    const std::size_t slash = path.rfind('/');
    const std::string_view name = slash == std::string_view::npos ? path : path.substr(slash + 1);
    const std::size_t dot = name.rfind('.');
    return dot == std::string_view::npos || dot == 0 ? std::string_view{} : name.substr(dot);
}

/// fileExtension() in lower case (ASCII), for comparing with ".exr", ".png", ...
inline std::string lowerCaseFileExtension(std::string_view path) {
    std::string extension(fileExtension(path));
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); });
    return extension;
}

}  // namespace versor
