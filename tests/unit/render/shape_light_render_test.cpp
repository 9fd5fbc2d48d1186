// Tiny renders of sphere and disk lights whose answer is known in closed form. A diffuse floor
// straight below one is lit by light sampling and by BSDF rays that cross the light, weighted
// by the power heuristic: a density that disagreed between the two (or a light that the rays
// missed) would bias the mean. A mirror floor shows the light by BSDF rays alone. And a light
// hidden from the camera is absent from camera rays only. A white glossy floor under a light
// that fills its sky reflects its radiance, through MIS of glossy BSDF rays.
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

// Looking straight down at the floor from 2 m with a 1 degree view (a patch 3.5 cm across, over
// which the answers below vary by less than 2e-4), the floor `material` and `lights`.
std::string floorUnder(const std::string& material, const std::string& lights) {
    return R"({
      "camera": {"position": [0, 2, 0], "look_at": [0, 0, 0], "up": [0, 0, -1], "fov": 1},
      "film": {"resolution": [16, 16], "spp": 16},
      "output": {"aovs": ["variance"]},
      "render": {"seed": 3},
      "materials": {"m": )" +
           material + R"(},
      "objects": [{"shape": "rectangle", "material": "m", "scale": 10}],
      "lights": )" +
           lights + "}";
}

const std::string kDiffuse = R"({"type": "diffuse", "albedo": [0.5, 0.5, 0.5]})";
const std::string kMirror = R"({"type": "conductor", "color": [0.9, 0.9, 0.9], "roughness": 0})";
// A point light beside the shape light makes selection local (per shading point), so the MIS
// densities carry a selection probability that depends on the point. It gives the point below
// the camera E = I cos / d^2 = 2 (1 / sqrt 10) / 10.
const std::string kPointLight = R"({"type": "point", "position": [3, 1, 0], "intensity": [2, 2, 2]})";
const double kPointLightReflected = 0.5 / std::numbers::pi * 2.0 / (10.0 * std::sqrt(10.0));

TEST(ShapeLightRender, DiffuseFloorUnderASphereLightReceivesItsIrradiance) {
    // The camera sits inside the sphere (whose inside is dark). A sphere wholly above the
    // horizon gives E = pi L r^2 cos / d^2: with r = 1.5, d = 2, L = 2, the floor's radiance
    // is albedo / pi * E = 0.5 * 2 * 2.25 / 4.
    const std::string sphere = R"({"type": "sphere", "position": [0, 2, 0], "radius": 1.5, "radiance": [2, 2, 2]})";
    const Image image = renderImage(sceneFromJson(floorUnder(kDiffuse, "[" + sphere + ", " + kPointLight + "]")));
    const double expected = 0.5625 + kPointLightReflected;
    EXPECT_EQ(expectCoveredPixelsNear(image, Rgb(Vec3{expected, expected, expected})), 16 * 16);
}

TEST(ShapeLightRender, MirrorFloorShowsTheSphereLightsRadiance) {
    const std::string sphere = R"({"type": "sphere", "position": [0, 2, 0], "radius": 1.5, "radiance": [2, 3, 4]})";
    const Image image = renderImage(sceneFromJson(floorUnder(kMirror, "[" + sphere + ", " + kPointLight + "]")));
    EXPECT_EQ(expectCoveredPixelsNear(image, {1.8f, 2.7f, 3.6f}, 1e-3), 16 * 16);
}

TEST(ShapeLightRender, DiffuseFloorUnderADiskLightReceivesItsIrradiance) {
    // A disc of radius R at height h facing down: E = pi L R^2 / (h^2 + R^2); the camera looks
    // through its back, which neither emits nor hides the floor.
    const std::string disk =
        R"({"type": "disk", "position": [0, 1, 0], "direction": [0, -1, 0], "radius": 0.5, "radiance": [3, 3, 3]})";
    const Image image = renderImage(sceneFromJson(floorUnder(kDiffuse, "[" + disk + ", " + kPointLight + "]")));
    const double expected = 0.5 * 3.0 * 0.25 / 1.25 + kPointLightReflected;
    EXPECT_EQ(expectCoveredPixelsNear(image, Rgb(Vec3{expected, expected, expected})), 16 * 16);
}

TEST(ShapeLightRender, MirrorFloorShowsTheDiskLightsRadiance) {
    const std::string disk =
        R"({"type": "disk", "position": [0, 1, 0], "direction": [0, -1, 0], "radius": 0.5, "radiance": [3, 2, 1]})";
    const Image image = renderImage(sceneFromJson(floorUnder(kMirror, "[" + disk + "]")));
    EXPECT_EQ(expectCoveredPixelsNear(image, {2.7f, 1.8f, 0.9f}, 1e-3), 16 * 16);
}

// The mean of the covered pixels' channel c.
double coveredMean(const Image& image, const char* channel) {
    const int a = image.channelIndex("A"), c = image.channelIndex(channel);
    double sum = 0.0;
    int covered = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            if (image.at(x, y, a) == 1.0f) {
                sum += image.at(x, y, c);
                ++covered;
            }
    return covered > 0 ? sum / covered : 0.0;
}

TEST(ShapeLightRender, GlossyFloorUnderAVastLightReflectsItsRadiance) {
    // A white principled floor (directional albedo 1 within 0.35%, scenes/README.md) under a
    // light that fills its sky: it reflects the light's radiance. Its glossy lobe finds the
    // light by both strategies, weighted against each other: the MIS weights of glossy BSDF
    // rays are what is tested. The sphere's cone misses the 2.6 degrees above the horizon,
    // the disc's far edge 0.06 degrees: under 0.3% of a cosine-weighted sky.
    const std::string white =
        R"({"type": "principled", "base_color": [1, 1, 1], "metallic": 0.5, "roughness": 0.3, "specular": 1})";
    const std::string sphere = R"({"type": "sphere", "position": [0, 1001, 0], "radius": 1000, "radiance": [2, 2, 2]})";
    const std::string disk = R"({"type": "disk", "position": [0, 1, 0], "direction": [0, -1, 0], "radius": 1000,
                                 "radiance": [2, 2, 2]})";
    for (const std::string& light : {sphere, disk}) {
        SCOPED_TRACE(light);
        const Image image = renderImage(sceneFromJson(floorUnder(white, "[" + light + "]")));
        EXPECT_NEAR(coveredMean(image, "R"), 2.0, 0.015 * 2.0);
    }
}

TEST(ShapeLightRender, ALightHiddenFromTheCameraIsMissingFromCameraRaysOnly) {
    // A sphere light between the camera and the floor covers the middle of the view. Lights are
    // not solid: a camera ray adds the light's radiance and goes on to the floor. Hidden, the
    // same paths see the floor alone, so the images differ by L exactly where the sphere is.
    const std::string scene = R"({
      "camera": {"position": [0, 2, 0], "look_at": [0, 0, 0], "up": [0, 0, -1], "fov": 30},
      "film": {"resolution": [16, 16], "spp": 4},
      "materials": {"m": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]}},
      "objects": [{"shape": "rectangle", "material": "m", "scale": 10}],
      "lights": [{"type": "sphere", "position": [0, 1, 0], "radius": 0.1, "radiance": [8, 8, 8])";
    const Image visible = renderImage(sceneFromJson(scene + "}]}"));
    const Image hidden = renderImage(sceneFromJson(scene + R"(, "camera_visible": false}]})"));
    const int r = visible.channelIndex("R");
    int covered = 0;
    for (int y = 0; y < visible.height(); ++y)
        for (int x = 0; x < visible.width(); ++x) {
            const float difference = visible.at(x, y, r) - hidden.at(x, y, r);
            if (difference == 0.0f) continue;
            ++covered;
            // Each of the pixel's samples either crosses the sphere (+8) or not.
            EXPECT_GT(difference, 0.0f) << "pixel " << x << ", " << y;
            EXPECT_LE(difference, 8.0f + 1e-4f) << "pixel " << x << ", " << y;
        }
    // The sphere's disc seen from 1 m, about 11.5 degrees across in a 30 degree view: 6 pixels
    // wide, some 30 pixels.
    EXPECT_GT(covered, 12);
    EXPECT_LT(covered, 60);
    EXPECT_NEAR(visible.at(8, 8, r) - hidden.at(8, 8, r), 8.0f, 1e-4f) << "the middle is wholly covered";
}

}  // namespace
}  // namespace versor
