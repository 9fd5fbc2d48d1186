// Renders of scenes whose answer is known in closed form: each pixel is checked against the
// formula within the noise its own variance channel reports, so the tests stay tight at low
// sample counts and fail on a bias far smaller than the noise of a single pixel.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#if defined(__x86_64__) || defined(__i386__)
#include <xmmintrin.h>
#endif

#include "tests/unit/render/render_test_support.h"

namespace versor {
namespace {

using test::expectCoveredPixelsNear;
using test::renderImage;
using test::sceneFromJson;

TEST(AnalyticRender, WhiteFurnaceSphereReflectsAlbedoTimesEnvironment) {
    // A convex diffuse object in a uniform environment L sees only the environment: a * L.
    const Scene scene = sceneFromJson(R"({
      "camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "fov": 40},
      "film": {"resolution": [24, 24], "spp": 32},
      "output": {"aovs": ["variance"]},
      "render": {"max_depth": 16, "seed": 3},
      "materials": {"m": {"type": "diffuse", "albedo": [0.5, 0.8, 1.0]}},
      "objects": [{"shape": "sphere", "material": "m"}],
      "environment": {"color": [2, 2, 2]}
    })");
    const Image image = renderImage(scene);
    EXPECT_GT(expectCoveredPixelsNear(image, {1.0f, 1.6f, 2.0f}), 150);
}

TEST(AnalyticRender, LambertPlaneUnderDirectionalLightFollowsTheCosineLaw) {
    // L = albedo / pi * E * cos(theta) for a light arriving at theta from the normal.
    const double theta = 60.0 * std::numbers::pi / 180.0;
    const Scene scene = sceneFromJson(R"({
      "camera": {"position": [0, 2, 0], "look_at": [0, 0, 0], "up": [0, 0, -1], "fov": 30},
      "film": {"resolution": [16, 16], "spp": 4},
      "output": {"aovs": ["variance"]},
      "materials": {"m": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]}},
      "objects": [{"shape": "rectangle", "material": "m", "scale": 10}],
      "lights": [{"type": "directional", "direction": [0.8660254037844386, -0.5, 0], "irradiance": [3, 2, 1]}]
    })");
    const Image image = renderImage(scene);
    const double k = 0.5 / std::numbers::pi * std::cos(theta);
    EXPECT_EQ(expectCoveredPixelsNear(image, Rgb(Vec3{3 * k, 2 * k, 1 * k})), 16 * 16);
}

TEST(AnalyticRender, PerfectMirrorShowsTheEnvironmentExactly) {
    // A conductor of colour 1 and roughness 0 reflects everything: it shows the environment.
    const Scene scene = sceneFromJson(R"({
      "camera": {"position": [0, 2, 2], "look_at": [0, 0, 0], "fov": 20},
      "film": {"resolution": [16, 16], "spp": 2},
      "output": {"aovs": ["variance"]},
      "materials": {"mirror": {"type": "conductor", "color": [1, 1, 1], "roughness": 0}},
      "objects": [{"shape": "rectangle", "material": "mirror", "scale": 20}],
      "environment": {"color": [0.25, 0.5, 0.75]}
    })");
    const Image image = renderImage(scene);
    EXPECT_EQ(expectCoveredPixelsNear(image, {0.25f, 0.5f, 0.75f}, 0.0), 16 * 16);
}

TEST(RenderDeterminism, OneAndTwoThreadsGiveBitIdenticalImages) {
    const Scene scene = sceneFromJson(R"({
      "camera": {"position": [0, 1, 3], "look_at": [0, 0.5, 0]},
      "film": {"resolution": [40, 24], "spp": 8},
      "output": {"aovs": ["albedo", "normal", "depth", "variance"]},
      "materials": {"white": {"type": "diffuse", "albedo": [0.7, 0.7, 0.7]},
                    "glass": {"type": "dielectric", "ior": 1.5},
                    "lamp": {"type": "emissive", "radiance": [8, 8, 8]}},
      "objects": [{"shape": "rectangle", "material": "white", "scale": 4},
                  {"shape": "sphere", "material": "glass", "translation": [0, 0.5, 0], "scale": 0.5},
                  {"shape": "disk", "material": "lamp", "translation": [0, 2, 0], "rotation": [1, 0, 0, 0]}],
      "environment": {"color": [0.1, 0.1, 0.2]}
    })");
    EXPECT_EQ(renderImage(scene, 1), renderImage(scene, 2));
}

#if defined(__x86_64__) || defined(__i386__)
TEST(RenderDeterminism, RenderingLeavesTheCallersFloatingPointModeAlone) {
    // Tiles flush denormals to zero; the calling thread runs tiles too and must get its own
    // mode back, or later arithmetic in the program would silently change.
    const unsigned int before = _mm_getcsr();
    test::renderImage(sceneFromJson(R"({"camera": {}, "film": {"resolution": [8, 8], "spp": 1},
      "materials": {"m": {"type": "diffuse"}}, "objects": [{"shape": "box", "material": "m"}]})"),
                      1);
    EXPECT_EQ(_mm_getcsr(), before);
}
#endif

}  // namespace
}  // namespace versor
