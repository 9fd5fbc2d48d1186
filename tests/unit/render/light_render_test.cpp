// Tiny renders of the lights whose answer is known: a sun with an angular diameter gives a
// plane facing it the irradiance it states, and a spot light lights nothing outside its cone.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/unit/render/render_test_support.h"

namespace versor {
namespace {

using test::expectCoveredPixelsNear;
using test::renderImage;
using test::sceneFromJson;

TEST(LightRender, PlaneFacingASunReceivesItsIrradiance) {
    // L = albedo / pi * E, whatever the disc's size: irradiance is that of the whole disc.
    const Scene scene = sceneFromJson(R"({
      "camera": {"position": [0, 2, 0], "look_at": [0, 0, 0], "up": [0, 0, -1], "fov": 30},
      "film": {"resolution": [16, 16], "spp": 16},
      "output": {"aovs": ["variance"]},
      "materials": {"m": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]}},
      "objects": [{"shape": "rectangle", "material": "m", "scale": 10}],
      "lights": [{"type": "directional", "direction": [0, -1, 0], "irradiance": [3, 2, 1], "angular_diameter": 40}]
    })");
    const Image image = renderImage(scene);
    const double k = 0.5 / std::numbers::pi;
    EXPECT_EQ(expectCoveredPixelsNear(image, Rgb(Vec3{3 * k, 2 * k, 1 * k})), 16 * 16);
}

TEST(LightRender, SpotLightLightsItsConeAndNothingOutside) {
    // Straight down from 2 m with a 10 degree hard-edged cone: a disc of radius 2 tan 10 = 0.35
    // m in a view 1.07 m across. The floor's only light is the spot's (one plane: no bounce).
    const Scene scene = sceneFromJson(R"({
      "camera": {"position": [0, 2, 0], "look_at": [0, 0, 0], "up": [0, 0, -1], "fov": 30},
      "film": {"resolution": [16, 16], "spp": 4},
      "materials": {"m": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]}},
      "objects": [{"shape": "rectangle", "material": "m", "scale": 10}],
      "lights": [{"type": "spot", "position": [0, 2, 0], "direction": [0, -1, 0], "intensity": [8, 8, 8],
                  "cone_angle": 10, "blend": 0}]
    })");
    const Image image = renderImage(scene);
    const int r = image.channelIndex("R");
    for (const auto& [x, y] : {std::pair{0, 0}, std::pair{15, 0}, std::pair{0, 15}, std::pair{15, 15}, std::pair{0, 8}})
        EXPECT_EQ(image.at(x, y, r), 0.0f) << "pixel " << x << ", " << y;
    // Near the axis, L = albedo / pi * I cos^3 theta / h^2, cos theta within 0.999 of 1.
    const double expected = 0.5 / std::numbers::pi * 8.0 / 4.0;
    for (const auto& [x, y] : {std::pair{7, 7}, std::pair{8, 8}})
        EXPECT_NEAR(image.at(x, y, r), expected, 0.005 * expected);
}

}  // namespace
}  // namespace versor
