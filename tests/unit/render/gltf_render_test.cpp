// A glTF file renders exactly as the scene file that says the same in Versor's JSON: the same
// mesh (as an OBJ), material, camera and lights give a bit-identical image.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "renderer/scene/gltf/gltf_scene.h"
#include "tests/unit/render/render_test_support.h"

namespace versor {
namespace {

TEST(GltfRender, AGltfRendersBitIdenticallyToTheEquivalentSceneFile) {
    Scene gltf = loadGltfScene(std::string(VERSOR_SOURCE_DIR) + "/tests/data/gltf/studio.gltf");
    // The field of view as the glTF's radians came back in degrees, to the bit.
    Scene json = loadSceneFromString(fmt::format(R"({{
        "camera": {{"position": [0, 0, 3], "rotation": [0, 0, 0, 1], "fov": {:.17g}}},
        "materials": {{"red": {{"type": "principled", "base_color": [0.8, 0.1, 0.1], "metallic": 0,
                                "roughness": 0.5, "double_sided": false}}}},
        "objects": [{{"mesh": "square.obj", "material": "red"}}],
        "lights": [{{"type": "point", "position": [0.5, 0.5, 1], "intensity": [2, 2, 2]}},
                   {{"type": "directional", "direction": [0, 0, -1], "irradiance": [1, 0.5, 0.25]}}]}})",
                                                 gltf.camera.verticalFovDegrees),
                                     "studio.json", std::string(VERSOR_SOURCE_DIR) + "/tests/data/gltf");
    for (Scene* scene : {&gltf, &json}) {
        scene->output.width = 24;
        scene->output.height = 18;
        scene->output.samplesPerPixel = 8;
    }
    const Image fromGltf = test::renderImage(gltf, 2);
    const Image fromJson = test::renderImage(json, 2);
    EXPECT_TRUE(fromGltf == fromJson);
    // And the square is in the picture, lit.
    EXPECT_GT(fromGltf.at(12, 9, fromGltf.channelIndex("R")), 0.05f);
}

}  // namespace
}  // namespace versor
