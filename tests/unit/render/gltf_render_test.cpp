// A glTF file renders exactly as the scene file that says the same in Versor's JSON: the same
// mesh (as an OBJ), material, camera and lights give a bit-identical image. Its vertex colours
// multiply the base colour (or a scene material's albedo) at every hit.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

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

Image tinyRender(Scene scene) {
    scene.output.width = 24;
    scene.output.height = 18;
    scene.output.samplesPerPixel = 8;
    return test::renderImage(scene, 2);
}

Scene placedSquare(const std::string& file, const std::string& material) {
    return loadSceneFromString(fmt::format(R"({{
        "camera": {{"position": [0, 0, 3], "rotation": [0, 0, 0, 1], "fov": 40}},
        "environment": {{"color": [1, 1, 1]}},
        "materials": {{{}}},
        "objects": [{{"gltf": "{}"}}]}})",
                                           material, file),
                               "placed.json", std::string(VERSOR_SOURCE_DIR) + "/tests/data/gltf");
}

TEST(GltfRender, VertexColoursMultiplyTheAlbedoAcrossTheSurface) {
    // A white diffuse square under a uniform sky of 1 reflects its albedo: here the vertex
    // colours, red on the left edge to green on the right, interpolated (the eight-lane
    // diffuse kernel shades it).
    const Image image =
        tinyRender(placedSquare("colours.gltf", R"("white": {"type": "diffuse", "albedo": [1, 1, 1]})"));
    const int r = image.channelIndex("R"), g = image.channelIndex("G"), b = image.channelIndex("B");
    const int a = image.channelIndex("A");
    // Each sample's red and green come from one path, so their share of a pixel is the share of
    // the colour there, whatever the noise; red + green is 1 to within it.
    int firstColumn = -1, lastColumn = -1, covered = 0;
    double sum = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            if (image.at(x, y, a) != 1.0f) continue;
            EXPECT_EQ(image.at(x, y, b), 0.0f) << x << ", " << y;
            sum += image.at(x, y, r) + image.at(x, y, g);
            ++covered;
            if (firstColumn < 0 || x < firstColumn) firstColumn = x;
            lastColumn = std::max(lastColumn, x);
        }
    ASSERT_GT(lastColumn - firstColumn, 5);
    EXPECT_NEAR(sum / covered, 1.0, 0.02);
    const auto redShare = [&](int x) { return image.at(x, 9, r) / (image.at(x, 9, r) + image.at(x, 9, g)); };
    // Near the red vertices red, near the green ones green, and red fading in between.
    EXPECT_GT(redShare(firstColumn), 0.85f);
    EXPECT_LT(redShare(lastColumn), 0.15f);
    for (int x = firstColumn; x < lastColumn; ++x) EXPECT_GT(redShare(x), redShare(x + 1)) << x;
}

TEST(GltfRender, NormalizedIntegerColoursRenderAsTheirFloats) {
    const Image fromFloats =
        tinyRender(loadGltfScene(std::string(VERSOR_SOURCE_DIR) + "/tests/data/gltf/colours.gltf"));
    for (const char* file : {"colours-ubyte.gltf", "colours-ushort.gltf"})
        EXPECT_TRUE(tinyRender(loadGltfScene(std::string(VERSOR_SOURCE_DIR) + "/tests/data/gltf/" + file)) ==
                    fromFloats)
            << file;
}

TEST(GltfRender, OneVertexColourEverywhereIsTheBaseColourTintedByIt) {
    // The principled material: the colour times the base colour factor, to the bit.
    const std::string dir = std::string(VERSOR_SOURCE_DIR) + "/tests/data/gltf/";
    EXPECT_TRUE(tinyRender(loadGltfScene(dir + "colours-uniform.gltf")) ==
                tinyRender(loadGltfScene(dir + "colours-uniform-tint.gltf")));
    // A scene's diffuse material on it (the eight-lane kernel's): its albedo tinted.
    const Image tinted =
        tinyRender(placedSquare("colours-uniform.gltf", R"("red": {"type": "diffuse", "albedo": [0.8, 0.1, 0.1]})"));
    const Image plain = tinyRender(loadSceneFromString(R"({
        "camera": {"position": [0, 0, 3], "rotation": [0, 0, 0, 1], "fov": 40},
        "environment": {"color": [1, 1, 1]},
        "materials": {"red": {"type": "diffuse", "albedo": [0.4, 0.1, 0.025]}},
        "objects": [{"mesh": "square.obj", "material": "red"}]})",
                                                       "plain.json", dir));
    EXPECT_TRUE(tinted == plain);
    // Reflecting the tinted albedo under the sky of 1: red 0.4, blue a sixteenth of it.
    const int r = tinted.channelIndex("R"), b = tinted.channelIndex("B");
    EXPECT_NEAR(tinted.at(12, 9, r), 0.4f, 0.04f);
    EXPECT_FLOAT_EQ(tinted.at(12, 9, b) * 16, tinted.at(12, 9, r));
}

}  // namespace
}  // namespace versor
