// The principled material in whole renders: a white furnace, where a convex object of a material
// that loses no energy vanishes into a uniform environment, at every roughness the issue names.
#include <gtest/gtest.h>

#include <string>

#include "tests/unit/render/render_test_support.h"

namespace versor {
namespace {

using test::expectCoveredPixelsNear;
using test::renderImage;
using test::sceneFromJson;

TEST(PrincipledRender, WhiteFurnaceSphereVanishesIntoTheEnvironmentAtEveryRoughness) {
    for (const char* metallic : {"0", "1"})
        for (const char* roughness : {"0", "0.3", "0.7", "1"}) {
            SCOPED_TRACE(std::string("metallic ") + metallic + ", roughness " + roughness);
            const Scene scene = sceneFromJson(std::string(R"({
              "camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "fov": 40},
              "film": {"resolution": [16, 16], "spp": 16},
              "output": {"aovs": ["variance"]},
              "render": {"max_depth": 64, "rr_start_depth": 64, "seed": 5},
              "materials": {"m": {"type": "principled", "base_color": [1, 1, 1], "metallic": )") +
                                              metallic + R"(, "roughness": )" + roughness + R"(}},
              "objects": [{"shape": "sphere", "material": "m"}],
              "environment": {"color": [2, 2, 2]}
            })");
            // The sphere's pixels are the environment, within their noise and the albedo table's
            // interpolation (at most 0.35% of it, at grazing angles).
            const Image image = renderImage(scene);
            EXPECT_GT(expectCoveredPixelsNear(image, {2.0f, 2.0f, 2.0f}), 60);
        }
}

// Smooth clear glass made with `transmission` loses nothing: it vanishes into the furnace too,
// which it does only if its inside is known (SurfaceShading::dielectric) and a refraction out
// of it scales radiance by eta^2 where one in scales it by 1 / eta^2.
TEST(PrincipledRender, SmoothTransmittingSphereVanishesIntoTheEnvironment) {
    const Scene scene = sceneFromJson(R"({
      "camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "fov": 40},
      "film": {"resolution": [16, 16], "spp": 16},
      "output": {"aovs": ["variance"]},
      "render": {"max_depth": 64, "rr_start_depth": 64, "seed": 7},
      "materials": {"m": {"type": "principled", "base_color": [1, 1, 1], "roughness": 0, "transmission": 1}},
      "objects": [{"shape": "sphere", "material": "m"}],
      "environment": {"color": [2, 2, 2]}
    })");
    EXPECT_GT(expectCoveredPixelsNear(renderImage(scene), {2.0f, 2.0f, 2.0f}), 60);
}

// A black material (no base colour, no specular) shows the black of an object that reflects
// nothing: every covered pixel exactly zero.
TEST(PrincipledRender, BlackMaterialRendersBlack) {
    const Scene scene = sceneFromJson(R"({
      "camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "fov": 40},
      "film": {"resolution": [8, 8], "spp": 4},
      "output": {"aovs": ["variance"]},
      "materials": {"m": {"type": "principled", "base_color": [0, 0, 0], "specular": 0}},
      "objects": [{"shape": "sphere", "material": "m"}],
      "environment": {"color": [2, 2, 2]}
    })");
    EXPECT_GT(expectCoveredPixelsNear(renderImage(scene), {0.0f, 0.0f, 0.0f}, 0.0), 20);
}

// An emitting principled surface shows its emission and still reflects: in a white furnace a
// white emitting sphere is the environment plus its emission.
TEST(PrincipledRender, EmissionAddsToWhatTheSurfaceReflects) {
    const Scene scene = sceneFromJson(R"({
      "camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "fov": 40},
      "film": {"resolution": [16, 16], "spp": 16},
      "output": {"aovs": ["variance"]},
      "render": {"max_depth": 64, "rr_start_depth": 64, "seed": 9},
      "materials": {"m": {"type": "principled", "base_color": [1, 1, 1], "roughness": 0.4,
                          "emission": [1, 0.5, 0.25], "emission_strength": 2}},
      "objects": [{"shape": "sphere", "material": "m"}],
      "environment": {"color": [2, 2, 2]}
    })");
    EXPECT_GT(expectCoveredPixelsNear(renderImage(scene), {4.0f, 3.0f, 2.5f}), 60);
}

}  // namespace
}  // namespace versor
