// The scene document: what it says about materials, lights, the spin and the file paths, checked
// by loading it with the ordinary scene loader.
#include <gtest/gtest.h>

#include <variant>

#include "renderer/core/error.h"
#include "renderer/core/warnings.h"
#include "renderer/geometry/obj_loader.h"
#include "renderer/scene/scene_loader.h"
#include "renderer/turntable/scene_json_format.h"
#include "renderer/turntable/turntable_scene.h"
#include "tests/unit/turntable/turntable_test_support.h"

namespace versor {
namespace {

const std::string kData = std::string(VERSOR_SOURCE_DIR) + "/tests/data/turntable";

TurntableSpec specFor(const std::string& obj) {
    TurntableSpec spec;
    spec.modelName = "model";
    spec.modelPath = obj;
    spec.outputPattern = "out/model.####.exr";
    spec.frames = 8;
    return spec;
}

struct Loaded {
    TurntableScene built;
    Scene scene;
};

Loaded buildAndLoad(const TurntableSpec& spec) {
    // two_parts.obj's "bare" slot is not in its MTL, which the loader rightly warns about.
    CollectingWarningSink warnings;
    const ScopedWarningSink scoped(warnings);
    Loaded result;
    result.built = buildTurntableScene(spec, loadObj(kData + "/" + spec.modelPath), spec.modelPath);
    result.scene = loadSceneFromString(formatSceneJson(result.built.document), "model.json", kData);
    return result;
}

const Material& slotMaterial(const Scene& scene, std::size_t slot) {
    return scene.materials[scene.objects[1].slotMaterials.at(slot)];
}

bool isClay(const Material& material) {
    const auto* diffuse = std::get_if<DiffuseMaterial>(&material.model);
    return diffuse != nullptr && material.name == "clay";
}

TEST(TurntableScene, ObjWithoutMtlIsClay) {
    const Loaded loaded = buildAndLoad(specFor("offset_box.obj"));
    EXPECT_EQ(loaded.built.document["objects"][1]["material"], "clay");
    EXPECT_TRUE(isClay(slotMaterial(loaded.scene, 0)));
}

TEST(TurntableScene, MtlMaterialsAreKeptAndOnlyUndefinedSlotsGetClay) {
    const Loaded loaded = buildAndLoad(specFor("two_parts.obj"));
    const auto& model = loaded.built.document["objects"][1];
    EXPECT_FALSE(model.contains("material"));
    EXPECT_EQ(model["materials"], (nlohmann::ordered_json{{"bare", "clay"}}));
    EXPECT_EQ(loaded.built.claySlots, std::vector<std::string>{"bare"});
    const auto& slots = loaded.scene.meshes[loaded.scene.objects[1].mesh].mesh.materialSlotNames;
    ASSERT_EQ(slots, (std::vector<std::string>{"painted", "bare"}));
    const Material& painted = slotMaterial(loaded.scene, 0);
    ASSERT_FALSE(isClay(painted));
    EXPECT_EQ(std::get<DiffuseMaterial>(painted.model).albedo, (Rgb{0.8f, 0.2f, 0.1f}));
    EXPECT_TRUE(isClay(slotMaterial(loaded.scene, 1)));
}

TEST(TurntableScene, ModelWhollyDefinedByItsMtlNamesNoMaterial) {
    const Loaded loaded = buildAndLoad(specFor("painted.obj"));
    const auto& model = loaded.built.document["objects"][1];
    EXPECT_FALSE(model.contains("material"));
    EXPECT_FALSE(model.contains("materials"));
    EXPECT_FALSE(isClay(slotMaterial(loaded.scene, 0)));
}

TEST(TurntableScene, ClayOptionOverridesTheMtl) {
    TurntableSpec spec = specFor("two_parts.obj");
    spec.clay = true;
    const Loaded loaded = buildAndLoad(spec);
    EXPECT_EQ(loaded.built.document["objects"][1]["material"], "clay");
    EXPECT_TRUE(isClay(slotMaterial(loaded.scene, 0)));
    EXPECT_TRUE(isClay(slotMaterial(loaded.scene, 1)));
}

TEST(TurntableScene, StudioHasGroundAndThreeAreaLightsThatDoNotMove) {
    const Loaded loaded = buildAndLoad(specFor("offset_box.obj"));
    const Scene& scene = loaded.scene;
    ASSERT_EQ(scene.objects.size(), 5u);
    EXPECT_EQ(scene.objects[0].name, "ground");
    int emissive = 0;
    for (std::size_t i = 2; i < 5; ++i) {
        EXPECT_TRUE(scene.objects[i].worldFromObject.isConstant()) << scene.objects[i].name;
        emissive += std::holds_alternative<EmissiveMaterial>(scene.materials[scene.objects[i].slotMaterials[0]].model);
    }
    EXPECT_EQ(emissive, 3);
    EXPECT_TRUE(scene.camera.worldFromCamera.isConstant());
    EXPECT_FALSE(scene.objects[1].worldFromObject.isConstant());
    EXPECT_FALSE(scene.environment.image.has_value());
}

TEST(TurntableScene, EnvironmentMapReplacesTheLights) {
    TurntableSpec spec = specFor("offset_box.obj");
    spec.environmentMap = std::string(VERSOR_SOURCE_DIR) + "/scenes/environments/sky.exr";
    const Loaded loaded = buildAndLoad(spec);
    ASSERT_EQ(loaded.scene.objects.size(), 2u);
    EXPECT_TRUE(loaded.scene.environment.image.has_value());
    for (const Material& material : loaded.scene.materials)
        EXPECT_FALSE(std::holds_alternative<EmissiveMaterial>(material.model)) << material.name;
}

TEST(TurntableScene, GroundNoneLeavesOutTheGroundAndLetsTheCameraLookUp) {
    TurntableSpec spec = specFor("offset_box.obj");
    spec.ground = TurntableGround::None;
    spec.elevationDegrees = -40;  // under the ground there would be
    const Loaded loaded = buildAndLoad(spec);
    ASSERT_EQ(loaded.scene.objects.size(), 4u);
    EXPECT_EQ(loaded.scene.objects[0].name, "model");
    EXPECT_FALSE(loaded.built.document["materials"].contains("ground"));
}

TEST(TurntableScene, ShadowCatcherGroundIsTheDiskAsACatcher) {
    TurntableSpec spec = specFor("offset_box.obj");
    const Loaded disk = buildAndLoad(spec);
    EXPECT_FALSE(disk.scene.objects[0].shadowCatcher);
    spec.ground = TurntableGround::ShadowCatcher;
    const Loaded catcher = buildAndLoad(spec);
    EXPECT_EQ(catcher.scene.objects[0].name, "ground");
    EXPECT_TRUE(catcher.scene.objects[0].shadowCatcher);
    EXPECT_FALSE(catcher.scene.objects[1].shadowCatcher);
    EXPECT_EQ(catcher.built.document["objects"][0]["scale"], disk.built.document["objects"][0]["scale"]);
}

TEST(TurntableScene, GroundIsDarkerThanTheClay) {
    const Loaded loaded = buildAndLoad(specFor("offset_box.obj"));
    const Rgb ground =
        std::get<DiffuseMaterial>(loaded.scene.materials[loaded.scene.objects[0].slotMaterials[0]].model).albedo;
    EXPECT_EQ(ground, (Rgb{kGroundAlbedo[0], kGroundAlbedo[1], kGroundAlbedo[2]}));
    EXPECT_LT(luminance(ground) * 4.0f, kClayAlbedo[1]) << "the clay would not stand out from it";
}

TEST(TurntableScene, BackgroundChangesWhatTheCameraSeesNotTheLight) {
    TurntableSpec spec = specFor("offset_box.obj");
    const Rgb studio{kStudioBackdrop[0], kStudioBackdrop[1], kStudioBackdrop[2]};
    const Loaded plain = buildAndLoad(spec);
    EXPECT_EQ(plain.scene.environment.color, studio);
    EXPECT_FALSE(plain.scene.environment.background);
    EXPECT_TRUE(plain.scene.environment.cameraVisible);

    spec.background = {TurntableBackground::Kind::Color, {0.25f, 0.5f, 1.0f}};
    const Loaded coloured = buildAndLoad(spec);
    EXPECT_EQ(coloured.scene.environment.color, studio);
    EXPECT_EQ(coloured.scene.environment.background, (Rgb{0.25f, 0.5f, 1.0f}));

    spec.background = {TurntableBackground::Kind::Transparent, {}};
    spec.environmentMap = std::string(VERSOR_SOURCE_DIR) + "/scenes/environments/sky.exr";
    const Loaded transparent = buildAndLoad(spec);
    EXPECT_TRUE(transparent.scene.environment.image.has_value());
    EXPECT_FALSE(transparent.scene.environment.cameraVisible);
    EXPECT_FALSE(transparent.scene.environment.background);
}

TEST(TurntableScene, SpinTurnsAboutTheAxisAndFollowsTheLoopRule) {
    TurntableSpec spec = specFor("offset_box.obj");
    spec.axis = {0, 0, 2};
    spec.turns = 2;
    const Loaded loaded = buildAndLoad(spec);
    const AnimatedTransform& model = loaded.scene.objects[1].worldFromObject;
    EXPECT_EQ(loaded.scene.animation.firstFrame, 1);
    EXPECT_EQ(loaded.scene.animation.lastFrame, 8);
    for (int frame = 1; frame <= 9; ++frame) {
        // Two turns over 8 frames, complete at frame 9 (not 8): 90 degrees a frame.
        const Quaternion expected = quaternionFromAxisAngleDegrees({0, 0, 1}, 90.0 * (frame - 1));
        EXPECT_NEAR(std::abs(dot(model.at(frame).rotation, expected)), 1.0, 1e-12) << "frame " << frame;
        EXPECT_EQ(model.at(frame).translation, -loaded.built.framing.modelPivot);
        EXPECT_EQ(model.at(frame).pivot, loaded.built.framing.modelPivot);
    }
}

TEST(TurntableScene, PathsAndSettingsAreWrittenAsGiven) {
    TurntableSpec spec = specFor("offset_box.obj");
    spec.width = 200;
    spec.height = 100;
    spec.samplesPerPixel = 5;
    const Loaded loaded = buildAndLoad(spec);
    EXPECT_EQ(loaded.built.document["objects"][1]["mesh"], "offset_box.obj");
    EXPECT_EQ(loaded.built.document["output"]["path"], "out/model.####.exr");
    EXPECT_EQ(loaded.scene.output.width, 200);
    EXPECT_EQ(loaded.scene.output.height, 100);
    EXPECT_EQ(loaded.scene.output.samplesPerPixel, 5);
    EXPECT_EQ(loaded.scene.output.path, kData + "/out/model.####.exr");
}

TEST(TurntableScene, CameraUnderTheGroundIsRefused) {
    TurntableSpec spec = specFor("offset_box.obj");
    spec.elevationDegrees = -40;
    try {
        buildTurntableScene(spec, loadObj(kData + "/offset_box.obj"), "offset_box.obj");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("under the ground"), std::string::npos) << e.what();
    }
}

TEST(ModelBounds, SinglePointIsRefused) {
    try {
        modelBounds(loadObj(kData + "/point.obj").mesh, "point.obj");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("point.obj: every vertex is at the same point"), std::string::npos)
            << e.what();
    }
}

TEST(ModelBounds, SpeckFarFromItsOriginIsRefused) {
    TriangleMesh mesh;
    mesh.positions = {{1e7f, 0, 0}, {1e7f + 1.0f, 0, 0}, {1e7f, 1.0f, 0}};
    mesh.triangles = {{0, 1, 2}};
    EXPECT_THROW(modelBounds(mesh, "far.obj"), Error);
    mesh.positions = {{1e5f, 0, 0}, {1e5f + 1.0f, 0, 0}, {1e5f, 1.0f, 0}};
    EXPECT_EQ(modelBounds(mesh, "near.obj").upper.x, 1e5 + 1.0);
}

}  // namespace
}  // namespace versor
