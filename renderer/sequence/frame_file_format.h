// Frames are written as OpenEXR only, so a frame's path must say so: a file named out.png or
// out.jpg holding EXR bytes deceives every program that trusts the name (and out.png would be
// overwritten by the frame's own PNG preview). Every place an output path is given (render and
// batch -o, a batch job line's -o, turntable -o, a scene's "output"/"path") refuses any other
// name rather than writing one format under another's name. A tone-mapped PNG comes from the
// scene's "output": {"preview": true}, beside the EXR.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace versor {

/// The extension every frame path (or output pattern) must end in, in any case (".EXR" too).
inline constexpr std::string_view kFrameExtension = ".exr";

/// Why `path` cannot name a frame file, in plain words without the path ("expected a file name
/// ending in .exr ..., found \".png\""); nullopt when its file name ends in kFrameExtension.
std::optional<std::string> frameExtensionProblem(std::string_view path);

}  // namespace versor
