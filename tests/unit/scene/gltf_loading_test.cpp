// Reading glTF files (renderer/scene/gltf/): the node hierarchy, shared meshes, animations as the
// same tracks a scene file's keys make, cameras and lights in Versor's units, GLB, and a clear
// error at the right JSON pointer for each defect in tests/data/gltf (made by make_fixtures.py).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "renderer/core/warnings.h"
#include "renderer/scene/gltf/gltf_accessor.h"
#include "renderer/scene/gltf/gltf_scene.h"
#include "renderer/scene/scene_loader.h"
#include "tests/unit/render/render_test_support.h"
#include "tests/unit/scene/scene_test_support.h"

namespace versor {
namespace {

using test::sceneErrorOf;

std::string fixture(const std::string& name) { return std::string(VERSOR_SOURCE_DIR) + "/tests/data/gltf/" + name; }

const SceneObject& objectNamed(const Scene& scene, const std::string& name) {
    for (const SceneObject& object : scene.objects)
        if (object.name == name) return object;
    ADD_FAILURE() << "no object " << name;
    return scene.objects.front();
}

void expectMatricesNear(const Mat4& a, const Mat4& b, double tolerance) {
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(a(r, c), b(r, c), tolerance) << "row " << r << ", column " << c;
}

TEST(GltfLoading, ChildrenArePlacedByTheirParentsTransformAndShareTheirMesh) {
    const Scene scene = loadGltfScene(fixture("hierarchy.gltf"));
    ASSERT_EQ(scene.objects.size(), 2u);
    const SceneObject& left = objectNamed(scene, "left");
    const SceneObject& right = objectNamed(scene, "right");
    EXPECT_EQ(left.mesh, right.mesh);
    EXPECT_EQ(scene.meshes.size(), 1u);
    // The parent: T(1, 2, 3) R_y(90) S(2); each child's own TRS after it (column vectors).
    const double s = std::sqrt(0.5);
    const Mat4 parent = toMatrix({{1, 2, 3}, normalize(Quaternion{0, s, 0, s}), {2, 2, 2}, {}});
    expectMatricesNear(toMatrix(left.worldFromObject.at(0)),
                       parent * toMatrix({{-1, 0, 0}, normalize(Quaternion{s, 0, 0, s}), {1, 1, 1}, {}}), 1e-12);
    expectMatricesNear(toMatrix(right.worldFromObject.at(0)),
                       parent * toMatrix({{1, 0, 0}, Quaternion::identity(), {1, 3, 1}, {}}), 1e-12);
    EXPECT_FALSE(scene.animation.animated);
}

// The fixture's rotation keys, the numbers as the file stores them (floats, not quite unit),
// written as a scene file's keyframes at 24 frames per second.
std::string keyframesAsJson() {
    const GltfFile file = GltfFile::read(fixture("animated.gltf"));
    const tinygltf::AnimationSampler& sampler = file.model().animations[0].samplers[0];
    const AccessorValues times = readAccessor(file, sampler.input, "", {"times", TINYGLTF_TYPE_SCALAR, {5126}});
    const AccessorValues values = readAccessor(file, sampler.output, "", {"keys", TINYGLTF_TYPE_VEC4, {5126}});
    std::string keys;
    for (std::size_t k = 0; k < times.count(); ++k)
        keys += fmt::format("{}{{\"frame\": {:.17g}, \"rotation\": [{:.17g}, {:.17g}, {:.17g}, {:.17g}]}}",
                            keys.empty() ? "" : ", ", times.values[k] * 24, values.at(k, 0), values.at(k, 1),
                            values.at(k, 2), values.at(k, 3));
    return fmt::format(R"({{"animation": {{"first_frame": 0, "last_frame": 48}},
        "camera": {{"position": [0, 0, 5], "look_at": [0, 0, 0]}},
        "materials": {{"clay": {{"type": "diffuse"}}}},
        "objects": [{{"shape": "sphere", "material": "clay", "keyframes": [{}]}}]}})",
                       keys);
}

TEST(GltfLoading, ARotationChannelIsTheSameSlerpTrackAsTheSameKeysInAScene) {
    const Scene gltf = loadGltfScene(fixture("animated.gltf"));
    EXPECT_TRUE(gltf.animation.animated);
    EXPECT_EQ(gltf.animation.firstFrame, 0);
    EXPECT_EQ(gltf.animation.lastFrame, 48);  // 2 s at 24 fps
    const RotationTrack& track = gltf.objects[0].worldFromObject.rotation;
    ASSERT_EQ(track.keys().size(), 6u);
    EXPECT_EQ(track.keys()[1].frame, 12.0);  // 0.5 s
    const Scene json = loadSceneFromString(keyframesAsJson(), "keys.json", ".");
    for (double frame = -2; frame <= 50; frame += 0.25) {
        const Quaternion a = gltf.objects[0].worldFromObject.at(frame).rotation;
        const Quaternion b = json.objects[0].worldFromObject.at(frame).rotation;
        EXPECT_EQ(a, b) << "frame " << frame;
    }
    // Keys 0 and 1 point into opposite hemispheres: the track takes the short way, 50 degrees.
    const Quaternion k0 = track.at(0), k1 = track.at(12), mid = track.at(6);
    EXPECT_NEAR(angularDistance(k0, mid) + angularDistance(mid, k1), angularDistance(k0, k1), 1e-12);
    EXPECT_NEAR(angularDistance(k0, k1), 50.0 * std::numbers::pi / 180.0, 1e-6);
}

TEST(GltfLoading, StepHoldsAndLinearScalesBetweenKeys) {
    const Scene scene = loadGltfScene(fixture("animated.gltf"));
    const AnimatedTransform& placed = scene.objects[0].worldFromObject;
    EXPECT_EQ(placed.at(23.9).translation, (Vec3{0, 0, 0}));
    EXPECT_EQ(placed.at(24).translation, (Vec3{0, 1, 0}));
    EXPECT_EQ(placed.at(12).scale, (Vec3{1.5, 1.5, 1.5}));
}

// glTF's cubic Hermite (Appendix C of the specification) with tangents per second, td seconds
// between the keys: the reference the tracks are held to.
template <typename T>
T hermite(const T& v0, const T& b0, const T& a1, const T& v1, double td, double t) {
    const double t2 = t * t, t3 = t2 * t;
    return (2 * t3 - 3 * t2 + 1) * v0 + (td * (t3 - 2 * t2 + t)) * b0 + (-2 * t3 + 3 * t2) * v1 + (td * (t3 - t2)) * a1;
}

TEST(GltfLoading, CubicSplineIsTheSpecificationsHermiteWithTheFilesTangents) {
    const Scene scene = loadGltfScene(fixture("cubicspline.gltf"));
    const AnimatedTransform& placed = scene.objects[0].worldFromObject;
    EXPECT_EQ(scene.animation.lastFrame, 48);
    const double s = std::sin(std::numbers::pi / 4);
    const Quaternion quarterTurn = normalize(Quaternion{0, float(s), 0, float(std::cos(std::numbers::pi / 4))});
    for (double frame = 0; frame <= 24; frame += 1.5) {
        const double t = frame / 24;  // 1 s between the rotation keys
        const Quaternion expected = normalize(
            hermite(Quaternion{0, 0, 0, 1}, Quaternion{0, 0.5, 0, 0}, Quaternion{0, 0.25, 0, 0}, quarterTurn, 1.0, t));
        const Quaternion q = placed.at(frame).rotation;
        EXPECT_NEAR(q.x, expected.x, 1e-12) << frame;
        EXPECT_NEAR(q.y, expected.y, 1e-12) << frame;
        EXPECT_NEAR(q.w, expected.w, 1e-12) << frame;
        const double u = frame / 48;  // 2 s between the translation keys
        const Vec3 p = hermite(Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{1, 1, 1}, 2.0, u);
        const Vec3 translation = placed.at(frame).translation;
        EXPECT_NEAR(translation.x, p.x, 1e-12) << frame;
        EXPECT_NEAR(translation.y, p.y, 1e-12) << frame;
        EXPECT_NEAR(translation.z, p.z, 1e-12) << frame;
    }
    // The tangents bend the path: midway it is not the straight blend of the keys.
    EXPECT_GT(std::abs(placed.at(24).translation.x - 0.5), 0.1);
}

TEST(GltfLoading, CameraAndLightsAreInVersorsUnits) {
    const Scene scene = loadGltfScene(fixture("studio.gltf"));
    EXPECT_NEAR(scene.camera.verticalFovDegrees, 40.0, 1e-12);
    EXPECT_EQ(scene.output.width, 640);
    EXPECT_EQ(scene.output.height, 480);  // aspectRatio 4:3
    EXPECT_EQ(scene.camera.worldFromCamera.at(0).translation, (Vec3{0, 0, 3}));
    ASSERT_EQ(scene.pointLights.size(), 1u);
    // 1366 candela are 2 W/sr at 683 lm/W; 683 lux are 1 W/m^2.
    EXPECT_EQ(scene.pointLights[0].intensity, (Rgb{2, 2, 2}));
    EXPECT_EQ(scene.pointLights[0].position, (Vec3{0.5, 0.5, 1}));
    ASSERT_EQ(scene.directionalLights.size(), 1u);
    EXPECT_EQ(scene.directionalLights[0].irradiance, (Rgb{1, 0.5f, 0.25f}));
    EXPECT_EQ(scene.directionalLights[0].direction, (Vec3{0, 0, -1}));  // a light shines down its -z
    const auto& principled = std::get<PrincipledMaterial>(scene.materials[scene.objects[0].slotMaterials[0]].model);
    EXPECT_EQ(principled.parameters.baseColor, (Rgb{0.8f, 0.1f, 0.1f}));
    EXPECT_EQ(principled.parameters.roughness, 0.5f);
    EXPECT_FALSE(principled.coverage.doubleSided);  // glTF's default
}

TEST(GltfLoading, AnOrthographicCameraKeepsItsMagnifications) {
    const Scene scene = loadGltfScene(fixture("orthographic.gltf"));
    EXPECT_EQ(scene.camera.orthographicHeight, 3.0);  // 2 ymag
    EXPECT_EQ(scene.output.width, 640);
    EXPECT_EQ(scene.output.height, 480);  // xmag : ymag = 4 : 3
    const Image image = [&] {
        Scene small = scene;
        small.output.width = 8;
        small.output.height = 6;
        small.output.samplesPerPixel = 1;
        return test::renderImage(small);
    }();
    // The unit square fills the middle third of a view 4 wide: columns 3 and 4 of 8 see it.
    const int alpha = image.channelIndex("A");
    EXPECT_EQ(image.at(3, 3, alpha), 1.0f);
    EXPECT_EQ(image.at(4, 2, alpha), 1.0f);
    EXPECT_EQ(image.at(1, 3, alpha), 0.0f);
    EXPECT_EQ(image.at(6, 3, alpha), 0.0f);
}

TEST(GltfLoading, AGlbHoldsTheSameSceneAsItsGltf) {
    const Scene text = loadGltfScene(fixture("studio.gltf"));
    const Scene binary = loadScene(fixture("studio.glb"));
    ASSERT_EQ(binary.meshes.size(), text.meshes.size());
    EXPECT_EQ(binary.meshes[0].mesh.positions, text.meshes[0].mesh.positions);
    EXPECT_EQ(binary.meshes[0].mesh.triangles, text.meshes[0].mesh.triangles);
    EXPECT_EQ(binary.pointLights[0].intensity, text.pointLights[0].intensity);
}

TEST(GltfLoading, WithoutLightsTheDefaultStudioLightsTheModel) {
    const Scene scene = loadGltfScene(fixture("hierarchy.gltf"));
    EXPECT_EQ(scene.directionalLights.size(), 1u);
    EXPECT_GT(scene.environment.color.x, 0.0f);
}

TEST(GltfLoading, ASceneFilePlacesAGltfBelowItsObjectAndRestylesItsMaterialsByName) {
    const Scene scene = loadSceneFromString(R"({
        "camera": {"position": [0, 0, 5]},
        "materials": {"red": {"type": "diffuse", "albedo": [0.2, 0.9, 0.2]}},
        "objects": [{"name": "asset", "gltf": "hierarchy.gltf", "translation": [0, 0, -2], "scale": 0.5}]})",
                                            "placed.json", fixture(""));
    ASSERT_EQ(scene.objects.size(), 2u);
    const Scene alone = loadGltfScene(fixture("hierarchy.gltf"));
    const Mat4 placement = toMatrix({{0, 0, -2}, Quaternion::identity(), {0.5, 0.5, 0.5}, {}});
    for (const char* node : {"left", "right"}) {
        const SceneObject& placed = objectNamed(scene, std::string("asset/") + node);
        expectMatricesNear(toMatrix(placed.worldFromObject.at(0)),
                           placement * toMatrix(objectNamed(alone, node).worldFromObject.at(0)), 1e-12);
        // The scene file's "red" stands in for the glTF's material of that name.
        EXPECT_TRUE(std::holds_alternative<DiffuseMaterial>(scene.materials[placed.slotMaterials[0]].model));
    }
    EXPECT_EQ(scene.inputFiles.front(), fixture("hierarchy.gltf"));
}

TEST(GltfLoading, APlacedGltfMayStayAtRestInOneMaterial) {
    const Scene scene = loadSceneFromString(R"({
        "camera": {"position": [0, 0, 5]},
        "materials": {"clay": {"type": "diffuse"}},
        "objects": [{"gltf": "animated.gltf", "animation": false, "material": "clay"}]})",
                                            "placed.json", fixture(""));
    EXPECT_TRUE(scene.objects[0].worldFromObject.isConstant());
    EXPECT_TRUE(std::holds_alternative<DiffuseMaterial>(scene.materials[scene.objects[0].slotMaterials[0]].model));
    EXPECT_EQ(scene.materials.size(), 1u);  // the glTF's own material is not brought in
}

TEST(GltfLoading, ANormalMappedSceneMaterialOnAPlacedGltfGivesItsMeshTangents) {
    const std::string json = R"({
        "camera": {"position": [0, 0, 5]},
        "materials": {"bumpy": {"type": "principled", "normal_map": "flat-normal.png"}},
        "objects": [{"gltf": "MESH", "material": "bumpy"}]})";
    const auto placing = [&](const std::string& file) {
        std::string text = json;
        text.replace(text.find("MESH"), 4, file);
        return text;
    };
    const Scene scene = loadSceneFromString(placing("hierarchy.gltf"), "placed.json", fixture(""));
    for (const SceneObject& object : scene.objects) {
        const TriangleMesh& mesh = scene.meshes[object.mesh].mesh;
        EXPECT_EQ(mesh.tangents.size(), mesh.positions.size()) << object.name;
    }
    // A mesh without texture coordinates cannot take one: an error at the object, not a read
    // past the tangents that are not there.
    const SceneError error =
        sceneErrorOf([&] { loadSceneFromString(placing("no-uvs.gltf"), "placed.json", fixture("")); });
    EXPECT_EQ(error.pointer(), "/objects/0");
    EXPECT_NE(error.message().find("material \"bumpy\" has a \"normal_map\", which needs texture coordinates"),
              std::string::npos)
        << error.what();
}

TEST(GltfLoading, APlacedGltfsAnimationStartsAtTheScenesFirstFrame) {
    const std::string json = R"({
        "animation": {"first_frame": 10, "last_frame": 70},
        "camera": {"position": [0, 0, 5]},
        "objects": [{"gltf": "animated.gltf", "animation": "spin"}]})";
    const Scene scene = loadSceneFromString(json, "placed.json", fixture(""));
    const Scene alone = loadGltfScene(fixture("animated.gltf"));
    EXPECT_EQ(scene.objects[0].name, "objects/0/spinner");
    // The same motion 10 frames later (to rounding: the placement composes, frames shift).
    for (double frame = 0; frame <= 48; frame += 0.5)
        EXPECT_LT(angularDistance(scene.objects[0].worldFromObject.at(10 + frame).rotation,
                                  alone.objects[0].worldFromObject.at(frame).rotation),
                  1e-12)
            << frame;
    std::string wrong = json;
    wrong.replace(wrong.find("\"spin\""), 6, "\"walk\"");
    const SceneError error = sceneErrorOf([&] { loadSceneFromString(wrong, "placed.json", fixture("")); });
    EXPECT_EQ(error.pointer(), "/objects/0/animation");
    EXPECT_NE(error.message().find("has no animation of that name or index; it has 0 \"spin\""), std::string::npos)
        << error.what();
}

TEST(GltfLoading, AnEmbeddedTextureIsDecodedOnceAndSampledAsTheFileSays) {
    const Scene scene = loadGltfScene(fixture("textured.gltf"));
    const auto& principled = std::get<PrincipledMaterial>(scene.materials[scene.objects[0].slotMaterials[0]].model);
    ASSERT_TRUE(principled.baseColorTexture);
    const Texture& texture = *principled.baseColorTexture->texture;
    ASSERT_EQ(texture.width(), 2);
    // Colour is sRGB-decoded; alpha is not. Row 0 is the image's top: red, green.
    const MipLevel& top = texture.level(0);
    EXPECT_EQ(top.width, 2);
    const Rgba blueTexel =
        texture.lookup({0.25f, 0.25f}, {TextureWrap::Clamp, TextureWrap::Clamp, TextureFilter::Nearest});
    EXPECT_EQ(blueTexel.rgb(), (Rgb{0, 0, 1}));
    const Rgba whiteTexel =
        texture.lookup({0.75f, 0.25f}, {TextureWrap::Clamp, TextureWrap::Clamp, TextureFilter::Nearest});
    EXPECT_EQ(whiteTexel.a, float(128.0 / 255.0));
    EXPECT_EQ(principled.baseColorTextureFactor, (Rgb{0.5f, 1, 1}));
    EXPECT_EQ(principled.coverage.alphaMode, AlphaMode::Blend);
    EXPECT_EQ(principled.coverage.alpha, 0.8f);
    const TextureSampling& sampling = principled.baseColorTexture->sampling;
    EXPECT_EQ(sampling.wrapU, TextureWrap::Clamp);
    EXPECT_EQ(sampling.wrapV, TextureWrap::Mirror);
    EXPECT_EQ(sampling.filter, TextureFilter::Nearest);
    EXPECT_FALSE(principled.baseColorTexture->transform.isIdentity());
    // The normal map reads the same image as data, decoded separately; its mesh has tangents.
    ASSERT_TRUE(principled.normalMap);
    EXPECT_NE(principled.normalMap->map.texture, principled.baseColorTexture->texture);
    EXPECT_EQ(principled.normalMap->scale, 0.5f);
    EXPECT_EQ(scene.meshes[scene.objects[0].mesh].mesh.tangents.size(),
              scene.meshes[scene.objects[0].mesh].mesh.positions.size());
}

TEST(GltfLoading, VertexColoursAreReadAsLinearColoursFromFloatsAndNormalizedIntegers) {
    const std::vector<Rgb> redGreen{{1, 0, 0}, {0, 1, 0}, {0, 1, 0}, {1, 0, 0}};
    for (const char* file : {"colours.gltf", "colours-ubyte.gltf", "colours-ushort.gltf"}) {
        const Scene scene = loadGltfScene(fixture(file));
        EXPECT_EQ(scene.meshes[scene.objects[0].mesh].mesh.colors, redGreen) << file;
    }
    const Scene uniform = loadGltfScene(fixture("colours-uniform.gltf"));
    EXPECT_EQ(uniform.meshes[uniform.objects[0].mesh].mesh.colors, std::vector<Rgb>(4, Rgb{0.5f, 1, 0.25f}));
    EXPECT_TRUE(loadGltfScene(fixture("studio.gltf")).meshes[0].mesh.colors.empty());
}

TEST(GltfLoading, VertexAlphaUnderATranslucentMaterialIsNotAppliedAndSaysSo) {
    CollectingWarningSink sink;
    const ScopedWarningSink scoped(sink);
    const Scene scene = loadGltfScene(fixture("colours-alpha.gltf"));
    EXPECT_EQ(scene.meshes[0].mesh.colors, std::vector<Rgb>(4, Rgb{1, 0, 0}));
    const std::vector<std::string> texts = sink.texts();
    ASSERT_EQ(texts.size(), 1u);
    EXPECT_NE(texts[0].find("warning: /meshes/0/primitives/0/attributes/COLOR_0: the alpha of vertex colours is "
                            "not supported"),
              std::string::npos)
        << texts[0];
    // colours.gltf (alpha 1, an opaque material) loads without one.
    CollectingWarningSink quiet;
    const ScopedWarningSink scopedQuiet(quiet);
    loadGltfScene(fixture("colours.gltf"));
    EXPECT_TRUE(quiet.texts().empty());
}

struct BadFile {
    const char* file;
    const char* pointer;
    const char* message;
};

class GltfBadInput : public testing::TestWithParam<BadFile> {};

TEST_P(GltfBadInput, IsAnErrorAtItsJsonPointer) {
    const BadFile bad = GetParam();
    const SceneError error = sceneErrorOf([&] { loadScene(fixture(bad.file)); });
    EXPECT_EQ(error.file(), fixture(bad.file));
    EXPECT_EQ(error.pointer(), bad.pointer) << error.what();
    EXPECT_NE(error.message().find(bad.message), std::string::npos) << error.what();
    if (!std::string(bad.pointer).empty()) {
        EXPECT_GT(error.line(), 0) << error.what();
    }
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures, GltfBadInput,
    testing::Values(BadFile{"bad-accessor-past-buffer.gltf", "/accessors/0", "run past the end of buffer view 0"},
                    BadFile{"bad-position-type.gltf", "/accessors/0", "POSITION needs a VEC3 accessor of FLOAT"},
                    BadFile{"bad-cycle.gltf", "/nodes/0", "the hierarchy has a cycle"},
                    BadFile{"bad-two-parents.gltf", "/nodes/1/children/0", "already has parent 0"},
                    BadFile{"bad-missing-bin.gltf", "", "missing.bin"}, BadFile{"bad-short-bin.gltf", "", "short.bin"},
                    BadFile{"bad-accessor-index.gltf", "", "primitive indices accessor out of bounds"},
                    BadFile{"bad-index-past-vertices.gltf", "/meshes/0/primitives/0/indices",
                            "index 2 is 7, past the primitive's 3 vertices"},
                    BadFile{"bad-nan-position.gltf", "/meshes/0/primitives/0/attributes/POSITION", "expected finite"},
                    BadFile{"bad-times-decrease.gltf", "/accessors/4", "strictly increase"},
                    BadFile{"bad-cubicspline-count.gltf", "/animations/0/samplers/0/output", "need 6 values"},
                    BadFile{"bad-zero-quaternion.gltf", "/accessors/5", "zero quaternion"},
                    BadFile{"bad-color-type.gltf", "/meshes/0/primitives/0/attributes/COLOR_0",
                            "expected a VEC3 or VEC4 accessor of colours, found accessor 4 of 2 component(s)"},
                    BadFile{"bad-color-nan.gltf", "/meshes/0/primitives/0/attributes/COLOR_0",
                            "COLOR_0 holds nan: expected finite numbers"},
                    BadFile{"bad-color-negative.gltf", "/meshes/0/primitives/0/attributes/COLOR_0",
                            "colour 3 is (1, -0.5, 0): expected components of at least 0"}),
    [](const testing::TestParamInfo<BadFile>& info) {
        std::string name = info.param.file;
        name = name.substr(4, name.size() - 9);  // "bad-" and ".gltf" off
        for (char& c : name)
            if (c == '-') c = '_';
        return name;
    });

}  // namespace
}  // namespace versor
