// A frame's path says its format, and every place an output path is given (render and batch -o,
// a batch job line's -o, turntable -o, a scene's "output"/"path") refuses a name that is not one
// of the formats Versor writes, rather than writing one format under another's name. .exr is
// the scene-linear OpenEXR frame; .png, .jpg/.jpeg and .tif/.tiff are pictures through the
// scene's display view and exposure (renderer/image/display_image_file.h). The turntable keeps
// EXR frames only: its contact sheet and preview are made from the scene-linear values.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace versor {

/// Which frame formats a path may name.
enum class FrameFormats {
    /// OpenEXR or a picture.
    Any,
    /// OpenEXR only.
    ExrOnly,
};

/// Why `path` cannot name a frame file, in plain words without the path ("expected a file name
/// ending in .exr, .png, ..., found \".gif\""); nullopt when its file name ends in an allowed
/// extension, in any case (".EXR" too).
std::optional<std::string> frameExtensionProblem(std::string_view path, FrameFormats allowed = FrameFormats::Any);

/// Whether `path` names a picture (.png, .jpg, .jpeg, .tif, .tiff) rather than an EXR.
bool isPictureFramePath(std::string_view path);

}  // namespace versor
