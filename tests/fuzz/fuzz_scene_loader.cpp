// Fuzz target: the scene loader (renderer/scene/scene_loader.h), JSON text to a Scene or a
// SceneError (or another versor::Error) naming the place. The private folder holds a mesh with
// materials and an environment map under plain names (cube.obj, two_materials.obj,
// sky.exr), so scenes that name them load all the way. Inputs that parse as JSON and hold a
// string with '/' or '\', or equal to "..", are skipped: such a string could be a path outside
// the private folder. Inputs that do not parse are always tried (they fail before any path is
// read), so the syntax-error reporting is fuzzed in full.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "renderer/core/error.h"
#include "renderer/scene/scene_loader.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

bool holdsPathOutsideFolder(const nlohmann::json& value) {
    if (value.is_string()) {
        const auto& text = value.get_ref<const std::string&>();
        return text.find_first_of("/\\") != std::string::npos || text == "..";
    }
    if (value.is_structured())
        for (const auto& element : value)
            if (holdsPathOutsideFolder(element)) return true;
    return false;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    const std::filesystem::path source = VERSOR_SOURCE_DIR;
    const std::filesystem::path& folder = versor::fuzz::privateFolder();
    for (const char* name : {"cube.obj", "two_materials.obj", "two_materials.mtl"})
        std::filesystem::copy_file(source / "tests/data/geometry" / name, folder / name);
    std::filesystem::copy_file(source / "scenes/environments/sky.exr", folder / "sky.exr");
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string text(versor::fuzz::asText(data, size));
    const nlohmann::json parsed = nlohmann::json::parse(text, nullptr, false);
    if (!parsed.is_discarded() && holdsPathOutsideFolder(parsed)) return 0;
    versor::fuzz::SilentWarningSink sink;
    const versor::ScopedWarningSink scope(sink);
    try {
        versor::loadSceneFromString(std::move(text), "scene.json", versor::fuzz::privateFolder().string());
    } catch (const versor::Error&) {}
    return 0;
}
