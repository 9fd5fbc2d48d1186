// The scene loader: a scene file becomes a Scene, and every bad input is an error that names
// the file, the line and the JSON path, says what was expected and what was found, and suggests
// the nearest valid name.
#include "renderer/scene/scene_loader.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "renderer/core/warnings.h"
#include "renderer/math/quaternion_interpolation.h"
#include "tests/unit/scene/scene_test_support.h"

namespace versor {
namespace {

using test::sceneErrorOf;

const std::string kDataDir = std::string(VERSOR_SOURCE_DIR) + "/tests/data/loader";

Scene load(const std::string& text) { return loadSceneFromString(text, "t.json", kDataDir); }

SceneError loadError(const std::string& text) {
    return sceneErrorOf([&] { load(text); });
}

// A minimal valid scene with `objects` spliced in.
std::string sceneWith(const std::string& objects, const std::string& extra = "") {
    return R"({"camera": {"position": [0, 0, 5]},
  "materials": {"white": {"type": "diffuse", "albedo": [0.8, 0.8, 0.8]}},
  "objects": )" +
           objects + extra + "}";
}

TEST(SceneLoader, AnOrthographicCameraHasAHeightAndNoLens) {
    const auto withCamera = [](const std::string& camera) {
        return R"({"camera": )" + camera + R"(, "materials": {"white": {"type": "diffuse"}},
                   "objects": [{"shape": "box", "material": "white"}]})";
    };
    EXPECT_EQ(
        load(withCamera(R"({"position": [0, 0, 5], "type": "orthographic", "height": 2.5})")).camera.orthographicHeight,
        2.5);
    EXPECT_EQ(load(withCamera(R"({"position": [0, 0, 5]})")).camera.orthographicHeight, 0.0);
    EXPECT_EQ(loadError(withCamera(R"({"position": [0, 0, 5], "type": "orthographic"})")).pointer(), "/camera");
    const SceneError fov =
        loadError(withCamera(R"({"position": [0, 0, 5], "type": "orthographic", "height": 2, "fov": 30})"));
    EXPECT_EQ(fov.pointer(), "/camera/fov");
    EXPECT_NE(fov.message().find("an orthographic camera has no \"fov\""), std::string::npos) << fov.what();
    EXPECT_EQ(loadError(withCamera(R"({"position": [0, 0, 5], "height": 2})")).pointer(), "/camera/height");
}

// An object too small for its distance from the origin keeps few distinct float coordinates:
// the loader says so, naming it, instead of letting it render as speckles.
TEST(SceneLoader, WarnsOfAnObjectTooSmallForItsDistanceFromTheOrigin) {
    CollectingWarningSink sink;
    const ScopedWarningSink scope(sink);
    // 1e-3 across at 1e3: 1e-3 over the float spacing 2^-14 there is 16 values, 4 bits.
    load(sceneWith(R"([{"shape": "box", "material": "white"},
                       {"name": "speck", "shape": "box", "material": "white", "scale": 1e-3,
                        "translation": [1000, 0, 0]}])"));
    ASSERT_EQ(sink.warnings().size(), 1u);
    EXPECT_EQ(sink.warnings()[0].path, "/objects/1");
    EXPECT_NE(sink.warnings()[0].message.find("\"speck\" keeps only 4.0 bits"), std::string::npos)
        << sink.warnings()[0].message;
}

TEST(SceneLoader, DoesNotWarnOfPrecisionAtTwelveBitsOrMore) {
    CollectingWarningSink sink;
    const ScopedWarningSink scope(sink);
    // 2^-2 across at 1e3 is 2^12 float spacings: 12 bits, just enough; a large floor at the
    // origin has plenty.
    load(sceneWith(R"([{"shape": "box", "material": "white", "scale": 0.25, "translation": [1000, 0, 0]},
                       {"shape": "rectangle", "material": "white", "scale": 30}])"));
    EXPECT_TRUE(sink.warnings().empty()) << sink.texts()[0];
}

TEST(SceneLoader, WarnsOfPrecisionAtTheFrameWhereAnAnimatedObjectIsFarthest) {
    CollectingWarningSink sink;
    const ScopedWarningSink scope(sink);
    load(sceneWith(R"([{"name": "drifter", "shape": "box", "material": "white", "scale": 1e-3,
                        "translation": {"start": [0, 0, 0], "end": [1000, 0, 0]}}])",
                   R"(, "animation": {"first_frame": 1, "last_frame": 9})"));
    ASSERT_EQ(sink.warnings().size(), 1u);
    EXPECT_NE(sink.warnings()[0].message.find("\"drifter\" keeps only 4.0 bits"), std::string::npos);
}

TEST(SceneLoader, ReadsEverySection) {
    const Scene scene = load(R"({
  "camera": {"position": [0, 1, 4], "look_at": [0, 1, 0], "fov": 30, "aperture": 0.1},
  "film": {"resolution": [64, 32], "spp": 8},
  "output": {"path": "out/x.exr", "pixel_type": "float", "compression": "piz", "aovs": ["albedo", "depth"], "preview": true},
  "render": {"max_depth": 3, "seed": 42, "rr_start_depth": 2, "threads": 1},
  "materials": {
    "white": {"type": "diffuse", "albedo": [0.8, 0.8, 0.8]},
    "gold": {"type": "conductor", "color": [1, 0.8, 0.3], "roughness": 0.3},
    "glass": {"type": "dielectric", "ior": 1.33},
    "lamp": {"type": "emissive", "radiance": [4, 4, 4], "two_sided": true}
  },
  "objects": [
    {"name": "ball", "shape": "sphere", "material": "gold", "translation": [1, 2, 3], "scale": 0.5},
    {"shape": "sphere", "material": "glass", "rotation": {"axis": [0, 1, 0], "angle": 90}}
  ],
  "lights": [{"type": "point", "position": [0, 3, 0], "intensity": [10, 10, 10]},
             {"type": "directional", "direction": [0, -2, 0], "irradiance": [1, 1, 1]}],
  "environment": {"color": [0.1, 0.2, 0.3]}
})");
    EXPECT_EQ(scene.output.width, 64);
    EXPECT_EQ(scene.output.height, 32);
    EXPECT_EQ(scene.output.samplesPerPixel, 8);
    EXPECT_EQ(scene.output.path, kDataDir + "/out/x.exr");
    EXPECT_EQ(scene.output.pixelType, ExrPixelType::Float);
    EXPECT_EQ(scene.output.compression, ExrCompression::Piz);
    EXPECT_TRUE(scene.output.aovs.albedo && scene.output.aovs.depth);
    EXPECT_FALSE(scene.output.aovs.normal || scene.output.aovs.variance);
    EXPECT_TRUE(scene.output.preview);
    EXPECT_EQ(scene.render.maxDepth, 3);
    EXPECT_EQ(scene.render.seed, 42u);
    EXPECT_EQ(scene.render.russianRouletteStartDepth, 2);
    EXPECT_EQ(scene.render.threads, 1);
    EXPECT_DOUBLE_EQ(scene.camera.verticalFovDegrees, 30);
    EXPECT_DOUBLE_EQ(scene.camera.lens.apertureRadius, 0.1);
    EXPECT_DOUBLE_EQ(scene.camera.lens.focusDistance, 4.0);  // defaults to the look-at distance
    ASSERT_EQ(scene.materials.size(), 4u);
    ASSERT_EQ(scene.objects.size(), 2u);
    EXPECT_EQ(scene.meshes.size(), 1u) << "two objects of one shape share one mesh";
    EXPECT_EQ(scene.objects[0].name, "ball");
    EXPECT_EQ(scene.objects[1].name, "objects/1");
    EXPECT_EQ(scene.objects[0].worldFromObject.at(0).translation, (Vec3{1, 2, 3}));
    EXPECT_EQ(scene.objects[0].worldFromObject.at(0).scale, (Vec3{0.5, 0.5, 0.5}));
    EXPECT_NEAR(
        angularDistance(scene.objects[1].worldFromObject.at(0).rotation, quaternionFromAxisAngleDegrees({0, 1, 0}, 90)),
        0.0, 1e-15);
    ASSERT_EQ(scene.pointLights.size(), 1u);
    ASSERT_EQ(scene.directionalLights.size(), 1u);
    EXPECT_EQ(scene.directionalLights[0].direction, (Vec3{0, -1, 0}));
    EXPECT_EQ(scene.environment.color, (Rgb{0.1f, 0.2f, 0.3f}));
    EXPECT_EQ(scene.sourceHash.size(), 16u);
}

TEST(SceneLoader, RotationFormsAgree) {
    const Scene scene = load(sceneWith(R"([
    {"shape": "box", "material": "white", "rotation": [0, 0.70710678118654752, 0, 0.70710678118654752]},
    {"shape": "box", "material": "white", "rotation": {"quaternion": [0, 0.70710678118654752, 0, 0.70710678118654752]}},
    {"shape": "box", "material": "white", "rotation": {"axis": [0, 2, 0], "angle": 90}},
    {"shape": "box", "material": "white", "rotation": {"axis": [0, 1, 0], "angle_rad": 1.5707963267948966}},
    {"shape": "box", "material": "white", "rotation": {"euler": [0, 90, 0], "order": "ZYX", "convention": "intrinsic"}}])"));
    for (const SceneObject& object : scene.objects)
        EXPECT_NEAR(
            angularDistance(object.worldFromObject.at(0).rotation, scene.objects[0].worldFromObject.at(0).rotation),
            0.0, 1e-12);
}

TEST(SceneLoader, MisspelledKeySuggestsTheNearestOne) {
    const SceneError error =
        loadError(sceneWith(R"([{"shape": "box", "material": "white", "rotaton": [0, 0, 0, 1]}])"));
    EXPECT_EQ(error.file(), "t.json");
    EXPECT_EQ(error.line(), 3);
    EXPECT_EQ(error.pointer(), "/objects/0/rotaton");
    EXPECT_NE(error.message().find("did you mean \"rotation\"?"), std::string::npos) << error.what();
}

TEST(SceneLoader, MisspelledSectionSuggestsTheNearestOne) {
    const SceneError error = loadError(sceneWith("[]", R"(, "enviroment": {"color": [1, 1, 1]})"));
    EXPECT_NE(error.message().find("did you mean \"environment\"?"), std::string::npos) << error.what();
}

TEST(SceneLoader, MissingMaterialSuggestsTheNearestOne) {
    const SceneError error = loadError(sceneWith(R"([{"shape": "box", "material": "whte"}])"));
    EXPECT_EQ(error.pointer(), "/objects/0/material");
    EXPECT_NE(error.message().find("material \"whte\" does not exist; did you mean \"white\"?"), std::string::npos)
        << error.what();
}

TEST(SceneLoader, WrongTypeSaysWhatWasExpectedAndFound) {
    const SceneError error = loadError(sceneWith("[]", R"(, "film": {"spp": "many"})"));
    EXPECT_EQ(error.pointer(), "/film/spp");
    EXPECT_NE(error.message().find("found a string \"many\""), std::string::npos) << error.what();
}

TEST(SceneLoader, DenoiseIsOnOffOrTemporal) {
    const auto denoiseOf = [](const std::string& value) {
        return load(sceneWith("[]", R"(, "output": {"denoise": )" + value + "}")).output.denoise;
    };
    EXPECT_EQ(denoiseOf("true"), DenoiseMode::EachFrame);
    EXPECT_EQ(denoiseOf("false"), DenoiseMode::Off);
    EXPECT_EQ(denoiseOf(R"("temporal")"), DenoiseMode::Temporal);
    EXPECT_TRUE(filmOptionsOf(load(sceneWith("[]", R"(, "output": {"denoise": "temporal"})")).output).motion);
    const SceneError error = loadError(sceneWith("[]", R"(, "output": {"denoise": "sometimes"})"));
    EXPECT_EQ(error.pointer(), "/output/denoise");
    EXPECT_NE(error.message().find("temporal"), std::string::npos) << error.what();
}

TEST(SceneLoader, MissingRequiredSectionIsAnError) {
    const SceneError error = loadError(R"({"objects": []})");
    EXPECT_NE(error.message().find("camera"), std::string::npos) << error.what();
}

TEST(SceneLoader, ZeroQuaternionIsAnError) {
    const SceneError error =
        loadError(sceneWith(R"([{"shape": "box", "material": "white", "rotation": [0, 0, 0, 0]}])"));
    EXPECT_EQ(error.pointer(), "/objects/0/rotation");
    EXPECT_NE(error.message().find("length 0"), std::string::npos) << error.what();
}

TEST(SceneLoader, NonUnitQuaternionIsNormalizedWithAWarning) {
    CollectingWarningSink sink;
    const ScopedWarningSink scope(sink);
    const Scene scene = load(sceneWith(R"([{"shape": "box", "material": "white", "rotation": [0, 0, 0, 2]}])"));
    EXPECT_EQ(scene.objects[0].worldFromObject.at(0).rotation, Quaternion::identity());
    ASSERT_EQ(sink.warnings().size(), 1u);
    EXPECT_EQ(sink.warnings()[0].path, "/objects/0/rotation");
    EXPECT_NE(sink.warnings()[0].message.find("length 2"), std::string::npos);
}

TEST(SceneLoader, ZeroAxisAndZeroScaleAreErrors) {
    EXPECT_EQ(
        loadError(sceneWith(R"([{"shape": "box", "material": "white", "rotation": {"axis": [0, 0, 0], "angle": 5}}])"))
            .pointer(),
        "/objects/0/rotation/axis");
    EXPECT_EQ(loadError(sceneWith(R"([{"shape": "box", "material": "white", "scale": [1, 0, 1]}])")).pointer(),
              "/objects/0/scale");
}

TEST(SceneLoader, HugeNumberIsAnError) {
    const SceneError error =
        loadError(sceneWith(R"([{"shape": "box", "material": "white", "translation": [1e400, 0, 0]}])"));
    EXPECT_EQ(error.line(), 3);
}

TEST(SceneLoader, ReflectanceAboveOneIsAnError) {
    const SceneError error = loadError(
        R"({"camera": {}, "materials": {"m": {"type": "diffuse", "albedo": [0.5, 1.5, 0.5]}}, "objects": []})");
    EXPECT_EQ(error.pointer(), "/materials/m/albedo/1");
}

TEST(SceneLoader, LookAtAndRotationTogetherAreAnError) {
    const SceneError error = loadError(
        R"({"camera": {"position": [0, 0, 1], "look_at": [0, 0, 0], "rotation": [0, 0, 0, 1]}, "objects": []})");
    EXPECT_EQ(error.pointer(), "/camera/rotation");
}

TEST(SceneLoader, LookAtAlongUpIsAnErrorAtLookAt) {
    const SceneError error = loadError(R"({"camera": {"position": [0, 0, 0], "look_at": [0, 5, 0]}, "objects": []})");
    EXPECT_EQ(error.pointer(), "/camera/look_at");
}

TEST(SceneLoader, MissingMeshFileNamesTheObjectAndTheFile) {
    const SceneError error = loadError(sceneWith(R"([{"mesh": "no_such.obj", "material": "white"}])"));
    EXPECT_EQ(error.pointer(), "/objects/0/mesh");
    EXPECT_NE(error.message().find("no_such.obj"), std::string::npos) << error.what();
}

TEST(SceneLoader, MalformedMeshNamesTheLineInTheObjFile) {
    const SceneError error = loadError(sceneWith(R"([{"mesh": "broken.obj", "material": "white"}])"));
    EXPECT_EQ(error.pointer(), "/objects/0/mesh");
    EXPECT_NE(error.message().find("broken.obj:4:"), std::string::npos) << error.what();
}

TEST(SceneLoader, MissingTextureNamesTheMaterial) {
    const SceneError error = loadError(
        R"({"camera": {}, "materials": {"wood": {"type": "diffuse", "albedo_texture": "wood.png"}}, "objects": []})");
    EXPECT_EQ(error.pointer(), "/materials/wood/albedo_texture");
    EXPECT_NE(error.message().find("wood.png"), std::string::npos) << error.what();
}

TEST(SceneLoader, ObjMaterialsMapOntoVersorMaterials) {
    const Scene scene = load(sceneWith(R"([{"mesh": "two_materials.obj"}, {"mesh": "two_materials.obj"}])"));
    ASSERT_EQ(scene.meshes.size(), 1u) << "one file, one mesh";
    const SceneObject& object = scene.objects[0];
    ASSERT_EQ(object.slotMaterials.size(), scene.meshes[0].mesh.materialSlotNames.size());
    bool sawPaint = false, sawLamp = false;
    for (std::size_t slot = 0; slot < object.slotMaterials.size(); ++slot) {
        const Material& m = scene.materials[object.slotMaterials[slot]];
        const std::string& name = scene.meshes[0].mesh.materialSlotNames[slot];
        if (name == "paint") {
            sawPaint = true;
            ASSERT_TRUE(std::holds_alternative<DiffuseMaterial>(m.model));
            EXPECT_EQ(std::get<DiffuseMaterial>(m.model).albedo, (Rgb{0.2f, 0.4f, 0.6f}));
        } else if (name == "lamp") {
            sawLamp = true;
            ASSERT_NE(m.emissive(), nullptr);
            EXPECT_EQ(m.emissive()->radiance, (Rgb{5, 4, 3}));
        }
    }
    EXPECT_TRUE(sawPaint && sawLamp);
}

TEST(SceneLoader, ObjectMaterialsOverrideSlotsByName) {
    const Scene scene = load(sceneWith(R"([{"mesh": "two_materials.obj", "materials": {"lamp": "white"}}])"));
    const auto& names = scene.meshes[0].mesh.materialSlotNames;
    for (std::size_t slot = 0; slot < names.size(); ++slot)
        if (names[slot] == "lamp") {
            EXPECT_EQ(scene.materials[scene.objects[0].slotMaterials[slot]].name, "white");
        }
    const SceneError error = loadError(sceneWith(R"([{"mesh": "two_materials.obj", "materials": {"lmp": "white"}}])"));
    EXPECT_NE(error.message().find("did you mean \"lamp\"?"), std::string::npos) << error.what();
}

TEST(SceneLoader, AnObjectMayBeAShadowCatcherThatDoesNotEmit) {
    const Scene scene = load(sceneWith(R"([{"shape": "disk", "material": "white", "shadow_catcher": true},
                                          {"shape": "sphere", "material": "white"}])"));
    EXPECT_TRUE(scene.objects[0].shadowCatcher);
    EXPECT_FALSE(scene.objects[1].shadowCatcher);
    EXPECT_TRUE(scene.output.aovs.shadowCatcher) << "the film's memory for it is counted";
    EXPECT_FALSE(load(sceneWith(R"([{"shape": "disk", "material": "white"}])")).output.aovs.shadowCatcher);
    const SceneError notBoolean =
        loadError(sceneWith(R"([{"shape": "disk", "material": "white", "shadow_catcher": 1}])"));
    EXPECT_EQ(notBoolean.pointer(), "/objects/0/shadow_catcher");
    const SceneError emits = loadError(R"({"camera": {},
      "materials": {"lamp": {"type": "emissive", "radiance": [1, 1, 1]}},
      "objects": [{"name": "floor", "shape": "disk", "material": "lamp", "shadow_catcher": true}]})");
    EXPECT_EQ(emits.pointer(), "/objects/0/shadow_catcher");
    EXPECT_NE(emits.message().find("\"floor\" is a shadow catcher and cannot emit light, but its material \"lamp\""),
              std::string::npos)
        << emits.what();
}

TEST(SceneLoader, ShapeWithoutMaterialIsAnError) {
    const SceneError error = loadError(sceneWith(R"([{"shape": "sphere"}])"));
    EXPECT_EQ(error.pointer(), "/objects/0");
    EXPECT_NE(error.message().find("no material"), std::string::npos) << error.what();
}

}  // namespace
}  // namespace versor

namespace versor {
namespace {

// The format reference's complete example must stay a scene that loads.
TEST(SceneLoader, TheReferenceExampleLoads) {
    std::ifstream file(std::string(VERSOR_SOURCE_DIR) + "/scenes/README.md");
    const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    const std::size_t begin = text.find("```json\n");
    ASSERT_NE(begin, std::string::npos);
    const std::size_t end = text.find("```", begin + 8);
    const Scene scene = loadSceneFromString(text.substr(begin + 8, end - begin - 8), "scenes/README.md", kDataDir);
    EXPECT_EQ(scene.objects.size(), 4u);
    EXPECT_EQ(scene.materials.size(), 4u);
}

}  // namespace
}  // namespace versor
