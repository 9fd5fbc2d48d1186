// Tiny renders of the lights whose answer is known: a sun with an angular diameter gives a
// plane facing it the irradiance it states, a spot light lights nothing outside its cone, and
// an environment hidden from the camera leaves the background black but lights the scene as
// a visible one does.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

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

TEST(LightRender, EnvironmentHiddenFromTheCameraStillLightsTheScene) {
    const std::string scene = R"({
      "camera": {"position": [0, 1, 4], "look_at": [0, 0.5, 0]},
      "film": {"resolution": [24, 16], "spp": 4},
      "materials": {"m": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]}},
      "objects": [{"shape": "sphere", "material": "m", "translation": [0, 0.5, 0], "scale": 0.5},
                  {"shape": "rectangle", "material": "m", "scale": 3}],
      "environment": {"color": [0.5, 0.7, 1.0])";
    const Image visible = renderImage(sceneFromJson(scene + "}}"));
    const Image hidden = renderImage(sceneFromJson(scene + R"(, "camera_visible": false}})"));
    const int a = visible.channelIndex("A");
    int background = 0, covered = 0;
    for (int y = 0; y < visible.height(); ++y)
        for (int x = 0; x < visible.width(); ++x) {
            for (const char* channel : {"R", "G", "B"}) {
                const int c = visible.channelIndex(channel);
                if (visible.at(x, y, a) == 0.0f) {
                    // The sky: the environment's colour when visible, black when hidden.
                    EXPECT_GT(visible.at(x, y, c), 0.4f);
                    EXPECT_EQ(hidden.at(x, y, c), 0.0f) << "pixel " << x << ", " << y;
                } else if (visible.at(x, y, a) == 1.0f) {
                    // Covered pixels: the same paths, lit the same, to the bit.
                    EXPECT_EQ(hidden.at(x, y, c), visible.at(x, y, c)) << "pixel " << x << ", " << y;
                }
            }
            background += visible.at(x, y, a) == 0.0f;
            covered += visible.at(x, y, a) == 1.0f;
        }
    EXPECT_GT(background, 50);
    EXPECT_GT(covered, 50);
}

}  // namespace
}  // namespace versor
