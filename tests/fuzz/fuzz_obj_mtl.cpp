// Fuzz target: the OBJ reader and the MTL reader behind it (renderer/geometry/obj_loader.h).
// The input up to its first NUL byte is written as input.obj, the rest as input.mtl, so an
// OBJ with "mtllib input.mtl" reaches the MTL reader with fuzzed text too. Inputs whose mtllib
// names hold '/', '\' (read as '/') or ".." are skipped: they could open files outside the
// private folder. The only result allowed besides a mesh is a versor::Error.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "renderer/core/error.h"
#include "renderer/geometry/obj_loader.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

// Whether an mtllib statement (up to its line's end) could name a file outside the folder.
bool namesOutsideFolder(std::string_view obj) {
    for (std::size_t at = obj.find("mtllib"); at != std::string_view::npos; at = obj.find("mtllib", at + 1)) {
        const std::string_view names = obj.substr(at, obj.find_first_of("\r\n", at) - at);
        if (names.find_first_of("/\\") != std::string_view::npos || names.find("..") != std::string_view::npos)
            return true;
    }
    return false;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text = versor::fuzz::asText(data, size);
    const std::size_t split = text.find('\0');
    const std::string_view obj = text.substr(0, split);
    if (namesOutsideFolder(obj)) return 0;
    const std::string_view mtl = split == std::string_view::npos ? std::string_view() : text.substr(split + 1);
    versor::fuzz::writeInput("input.mtl", mtl);
    const auto path = versor::fuzz::writeInput("input.obj", obj);
    versor::fuzz::SilentWarningSink sink;
    const versor::ScopedWarningSink scope(sink);
    try {
        versor::loadObj(path);
    } catch (const versor::Error&) {}
    return 0;
}
