// The glTF loader against fuzz_gltf's findings (tests/data/fuzz-regressions/gltf/): each input
// is refused with a SceneError at the JSON pointer of its defect, where it once crashed or
// exhausted memory. Every file in the folder must be listed here, so none is left unreplayed.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

#include "renderer/scene/gltf/gltf_scene.h"
#include "tests/unit/scene/scene_test_support.h"

namespace versor {
namespace {

const std::filesystem::path kRegressions =
    std::filesystem::path(VERSOR_SOURCE_DIR) / "tests/data/fuzz-regressions/gltf";

// Each input and the pointer its error names.
const std::map<std::string, std::string> kExpectedPointers = {
    // A VEC3 POSITION accessor without a buffer view and 2^27 elements: 3 GiB of zeros.
    {"unbacked-vec3-134217728.gltf", "/accessors/0/count"},
};

TEST(GltfFuzzRegressions, EachInputIsRefusedAtItsDefect) {
    std::size_t replayed = 0;
    for (const auto& entry : std::filesystem::directory_iterator(kRegressions)) {
        const std::string name = entry.path().filename().string();
        const auto expected = kExpectedPointers.find(name);
        if (expected == kExpectedPointers.end()) {
            ADD_FAILURE() << name << " is not listed in kExpectedPointers";
            continue;
        }
        const SceneError error = test::sceneErrorOf([&] { loadGltfScene(entry.path().string()); });
        EXPECT_EQ(error.pointer(), expected->second) << name << ": " << error.what();
        ++replayed;
    }
    EXPECT_EQ(replayed, kExpectedPointers.size());
}

}  // namespace
}  // namespace versor
