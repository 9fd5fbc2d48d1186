// The "lights" array and the environment's lighting keys: spot lights, sphere and disk lights,
// a sun's angular diameter, power in watts, an environment hidden from the camera, and every bad value an error at its
// JSON path saying what was expected.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "renderer/scene/scene_loader.h"
#include "tests/unit/scene/scene_test_support.h"

namespace versor {
namespace {

using test::sceneErrorOf;

constexpr double kDegree = std::numbers::pi / 180.0;

// A scene with nothing but a camera and these lights.
Scene loadLights(const std::string& lights, const std::string& extra = "") {
    return loadSceneFromString(R"({"camera": {}, "objects": [], "lights": )" + lights + extra + "}", "t.json", ".");
}

SceneError lightsError(const std::string& lights, const std::string& extra = "") {
    return sceneErrorOf([&] { loadLights(lights, extra); });
}

void expectErrorAt(const SceneError& error, const std::string& pointer, const std::string& text) {
    EXPECT_EQ(error.file(), "t.json");
    EXPECT_EQ(error.pointer(), pointer) << error.what();
    EXPECT_NE(error.message().find(text), std::string::npos) << error.what();
}

TEST(LightLoading, ReadsASpotLightWithItsBlendAsTheInnerCone) {
    const Scene scene = loadLights(R"([
      {"type": "spot", "position": [0, 3, 0], "direction": [0, -2, 0], "intensity": [5, 5, 5],
       "cone_angle": 30, "blend": 0.25},
      {"type": "spot", "position": [0, 3, 0], "direction": [1, 0, 0], "intensity": [1, 1, 1],
       "cone_angle": 40, "inner_cone_angle": 10},
      {"type": "spot", "position": [0, 3, 0], "direction": [1, 0, 0], "intensity": [1, 1, 1], "cone_angle": 20}])");
    ASSERT_EQ(scene.spotLights.size(), 3u);
    const SpotLightSettings& spot = scene.spotLights[0];
    EXPECT_EQ(spot.position, (Vec3{0, 3, 0}));
    EXPECT_EQ(spot.direction, (Vec3{0, -1, 0}));
    EXPECT_EQ(spot.intensity, (Rgb{5, 5, 5}));
    EXPECT_NEAR(spot.outerAngle, 30 * kDegree, 1e-15);
    EXPECT_NEAR(spot.innerAngle, 30 * 0.75 * kDegree, 1e-15);  // inner = outer (1 - blend)
    EXPECT_NEAR(scene.spotLights[1].innerAngle, 10 * kDegree, 1e-15);
    EXPECT_NEAR(scene.spotLights[2].innerAngle, 20 * 0.85 * kDegree, 1e-15);  // Blender's default blend 0.15
}

TEST(LightLoading, PowerInWattsIsIntensityTimesFourPiForPointAndSpotLights) {
    const Scene scene = loadLights(R"([
      {"type": "point", "position": [0, 3, 0], "power": 100},
      {"type": "point", "position": [0, 3, 0], "power": [10, 20, 40]},
      {"type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0], "power": 50, "cone_angle": 30}])");
    ASSERT_EQ(scene.pointLights.size(), 2u);
    ASSERT_EQ(scene.spotLights.size(), 1u);
    const double fourPi = 4.0 * std::numbers::pi;
    // The intensity integrated over the sphere gives back the watts (of a point light; a spot
    // light, as Blender's, is that point light masked by its cone).
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(scene.pointLights[0].intensity[c] * fourPi, 100.0, 1e-4);
    EXPECT_NEAR(scene.pointLights[1].intensity.x * fourPi, 10.0, 1e-5);
    EXPECT_NEAR(scene.pointLights[1].intensity.z * fourPi, 40.0, 1e-5);
    EXPECT_NEAR(scene.spotLights[0].intensity.y * fourPi, 50.0, 1e-4);
}

TEST(LightLoading, IntensityAndPowerAreOneOrTheOther) {
    expectErrorAt(lightsError(R"([{"type": "point", "position": [0, 3, 0], "intensity": [1, 1, 1], "power": 5}])"),
                  "/lights/0/power", "either \"intensity\" or \"power\", not both");
    expectErrorAt(lightsError(R"([{"type": "point", "position": [0, 3, 0]}])"), "/lights/0",
                  "a point light needs \"intensity\" (W/sr) or \"power\" (W)");
    expectErrorAt(lightsError(R"([{"type": "point", "position": [0, 3, 0], "power": -1}])"), "/lights/0/power",
                  "found the number -1");
    expectErrorAt(
        lightsError(R"([{"type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0], "cone_angle": 30}])"),
        "/lights/0", "a spot light needs \"intensity\"");
}

TEST(LightLoading, BadSpotConesAreErrorsAtTheirKeys) {
    const std::string spot =
        R"([{"type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0], "intensity": [1, 1, 1], )";
    expectErrorAt(lightsError(spot + R"("cone_angle": 95}])"), "/lights/0/cone_angle", "found the number 95");
    expectErrorAt(lightsError(spot + R"("cone_angle": 30, "blend": 1.5}])"), "/lights/0/blend", "found the number 1.5");
    expectErrorAt(lightsError(spot + R"("cone_angle": 30, "inner_cone_angle": 35}])"), "/lights/0/inner_cone_angle",
                  "found the number 35");
    expectErrorAt(lightsError(spot + R"("cone_angle": 30, "blend": 0.1, "inner_cone_angle": 20}])"),
                  "/lights/0/inner_cone_angle", "either \"blend\" or \"inner_cone_angle\", not both");
    expectErrorAt(lightsError(spot + R"("blend": 0.1}])"), "/lights/0", "cone_angle");
    expectErrorAt(
        lightsError(R"([{"type": "spot", "position": [0, 3, 0], "direction": [0, 0, 0], "intensity": [1, 1, 1],
                                   "cone_angle": 30}])"),
        "/lights/0/direction", "zero vector");
    expectErrorAt(lightsError(spot + R"("cone_angle": 30, "radius": 1}])"), "/lights/0/radius", "radius");
}

TEST(LightLoading, ReadsSphereAndDiskLights) {
    const Scene scene = loadLights(R"([
      {"type": "sphere", "position": [1, 2, 3], "radius": 0.5, "radiance": [4, 5, 6], "camera_visible": false},
      {"type": "disk", "position": [0, 3, 0], "direction": [0, -2, 0], "radius": 0.25, "radiance": [1, 2, 3],
       "two_sided": true}])");
    ASSERT_EQ(scene.sphereLights.size(), 1u);
    ASSERT_EQ(scene.diskLights.size(), 1u);
    const SphereLightSettings& sphere = scene.sphereLights[0];
    EXPECT_EQ(sphere.position, (Vec3{1, 2, 3}));
    EXPECT_EQ(sphere.radius, 0.5);
    EXPECT_EQ(sphere.radiance, (Rgb{4, 5, 6}));
    EXPECT_FALSE(sphere.cameraVisible);
    const DiskLightSettings& disk = scene.diskLights[0];
    EXPECT_EQ(disk.direction, (Vec3{0, -1, 0}));
    EXPECT_EQ(disk.radius, 0.25);
    EXPECT_EQ(disk.radiance, (Rgb{1, 2, 3}));
    EXPECT_TRUE(disk.twoSided);
    EXPECT_TRUE(disk.cameraVisible) << "visible by default";
    EXPECT_FALSE(loadLights(R"([{"type": "disk", "position": [0, 3, 0], "direction": [0, -1, 0], "radius": 1,
                                "radiance": [1, 1, 1]}])")
                     .diskLights[0]
                     .twoSided)
        << "one-sided by default";
}

TEST(LightLoading, PowerInWattsOfSphereAndDiskLightsIsPiTimesAreaTimesRadiance) {
    // Blender's convention: a point lamp of radius r and power P is a sphere of radiance
    // P / (4 pi^2 r^2); a disk area lamp emits P / (pi^2 r^2) from its front.
    const Scene scene = loadLights(R"([
      {"type": "sphere", "position": [0, 2, 0], "radius": 0.5, "power": 100},
      {"type": "disk", "position": [0, 2, 0], "direction": [0, -1, 0], "radius": 0.5, "power": [10, 20, 40]},
      {"type": "disk", "position": [0, 2, 0], "direction": [0, -1, 0], "radius": 0.5, "power": 10, "two_sided": true}])");
    const double pi = std::numbers::pi;
    EXPECT_NEAR(scene.sphereLights[0].radiance.x, 100.0 / (4.0 * pi * pi * 0.25), 1e-5);
    EXPECT_NEAR(scene.diskLights[0].radiance.x, 10.0 / (pi * pi * 0.25), 1e-5);
    EXPECT_NEAR(scene.diskLights[0].radiance.z, 40.0 / (pi * pi * 0.25), 1e-5);
    EXPECT_NEAR(scene.diskLights[1].radiance.x, 10.0 / (2.0 * pi * pi * 0.25), 1e-5) << "split over both faces";
}

TEST(LightLoading, BadSphereAndDiskLightsAreErrorsAtTheirKeys) {
    expectErrorAt(lightsError(R"([{"type": "sphere", "position": [0, 3, 0], "radius": 0, "power": 5}])"),
                  "/lights/0/radius", "found the number 0");
    expectErrorAt(lightsError(R"([{"type": "sphere", "position": [0, 3, 0], "radius": 1e9, "power": 5}])"),
                  "/lights/0/radius", "found the number");
    expectErrorAt(lightsError(R"([{"type": "sphere", "position": [0, 3, 0], "power": 5}])"), "/lights/0", "radius");
    expectErrorAt(lightsError(R"([{"type": "sphere", "position": [0, 3, 0], "radius": 1}])"), "/lights/0",
                  "a sphere light needs \"radiance\" (W/(m^2 sr)) or \"power\" (W)");
    expectErrorAt(
        lightsError(R"([{"type": "sphere", "position": [0, 3, 0], "radius": 1, "radiance": [1, 1, 1], "power": 5}])"),
        "/lights/0/power", "either \"radiance\" or \"power\", not both");
    expectErrorAt(lightsError(R"([{"type": "sphere", "position": [0, 3, 0], "radius": 1, "power": 5,
                                   "direction": [0, 1, 0]}])"),
                  "/lights/0/direction", "direction");
    expectErrorAt(lightsError(R"([{"type": "disk", "position": [0, 3, 0], "direction": [0, 0, 0], "radius": 1,
                                   "power": 5}])"),
                  "/lights/0/direction", "zero vector");
    expectErrorAt(lightsError(R"([{"type": "disk", "position": [0, 3, 0], "radius": 1, "power": 5}])"), "/lights/0",
                  "direction");
    expectErrorAt(lightsError(R"([{"type": "disk", "position": [0, 3, 0], "direction": [0, -1, 0], "radius": 1,
                                   "power": 5, "two_sided": 1}])"),
                  "/lights/0/two_sided", "found the number 1");
}

TEST(LightLoading, ReadsASunsAngularDiameterInDegrees) {
    const Scene scene = loadLights(R"([
      {"type": "directional", "direction": [0, -1, 0], "irradiance": [1, 1, 1], "angular_diameter": 0.53},
      {"type": "directional", "direction": [0, -1, 0], "irradiance": [1, 1, 1]}])");
    ASSERT_EQ(scene.directionalLights.size(), 2u);
    EXPECT_NEAR(scene.directionalLights[0].angularDiameter, 0.53 * kDegree, 1e-15);
    EXPECT_EQ(scene.directionalLights[1].angularDiameter, 0.0) << "parallel light by default";
    expectErrorAt(lightsError(R"([{"type": "directional", "direction": [0, -1, 0], "irradiance": [1, 1, 1],
                                   "angular_diameter": 200}])"),
                  "/lights/0/angular_diameter", "found the number 200");
    expectErrorAt(lightsError(R"([{"type": "directional", "direction": [0, -1, 0], "irradiance": [1, 1, 1],
                                   "angular_diameter": -1}])"),
                  "/lights/0/angular_diameter", "found the number -1");
}

TEST(LightLoading, AnEnvironmentCanBeHiddenFromTheCamera) {
    EXPECT_TRUE(loadLights("[]", R"(, "environment": {"color": [1, 1, 1]})").environment.cameraVisible);
    EXPECT_FALSE(loadLights("[]", R"(, "environment": {"color": [1, 1, 1], "camera_visible": false})")
                     .environment.cameraVisible);
    expectErrorAt(lightsError("[]", R"(, "environment": {"color": [1, 1, 1], "camera_visible": "no"})"),
                  "/environment/camera_visible", "found a string \"no\"");
}

TEST(LightLoading, AnEnvironmentCanShowTheCameraABackgroundOfItsOwn) {
    EXPECT_FALSE(loadLights("[]", R"(, "environment": {"color": [1, 1, 1]})").environment.background);
    const Scene scene = loadLights("[]", R"(, "environment": {"color": [1, 1, 1], "background": [0.2, 0.3, 0.4]})");
    EXPECT_EQ(scene.environment.background, (Rgb{0.2f, 0.3f, 0.4f}));
    EXPECT_EQ(scene.environment.color, (Rgb{1, 1, 1})) << "the environment still lights the scene";
    expectErrorAt(lightsError("[]", R"(, "environment": {"color": [1, 1, 1], "background": [0.2, -1, 0.4]})"),
                  "/environment/background/1", "expected a value >= 0");
    expectErrorAt(
        lightsError("[]", R"(, "environment": {"color": [1, 1, 1], "background": [0, 0, 0], "camera_visible": false})"),
        "/environment/background", "give either it or \"background\", not both");
}

// The file also seeds the scene loader's fuzzing corpus (tests/fuzz/make_corpus.sh) with every
// kind of light and key.
TEST(LightLoading, AFileWithEveryKindOfLightLoads) {
    const Scene scene = loadScene(test::dataPath("lights.json"));
    EXPECT_EQ(scene.pointLights.size(), 2u);
    EXPECT_EQ(scene.spotLights.size(), 2u);
    EXPECT_EQ(scene.sphereLights.size(), 2u);
    EXPECT_EQ(scene.diskLights.size(), 2u);
    ASSERT_EQ(scene.directionalLights.size(), 2u);
    EXPECT_GT(scene.directionalLights[0].angularDiameter, 0.0);
    EXPECT_FALSE(scene.environment.cameraVisible);
}

}  // namespace
}  // namespace versor
