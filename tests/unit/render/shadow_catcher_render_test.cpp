// Shadow catchers: a sphere over a catcher plane under a low sun. The camera sees the background
// through the plane, and the sphere's shadow on it as alpha; every ray but the camera's sees the
// plane's material, so the sphere renders as it would over an ordinary plane.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "tests/unit/render/render_test_support.h"

namespace versor {
namespace {

using test::renderImage;
using test::sceneFromJson;

// The sun comes down at 37 degrees from the horizon along +x, so the sphere (radius 0.5, centre
// 1 up) throws its umbra around x = 4/3 on the plane, where the camera looks straight down. The
// sphere itself is seen near the image's left edge; the image's right quarter is lit plane.
std::string sphereOverPlane(bool catcher, const std::string& environment) {
    return std::string(R"({
      "camera": {"position": [1.3333, 6, 0], "look_at": [1.3333, 0, 0], "up": [0, 0, -1], "fov": 40},
      "film": {"resolution": [32, 32], "spp": 32},
      "output": {"aovs": ["albedo"]},
      "render": {"max_depth": 4, "seed": 5},
      "materials": {"clay": {"type": "diffuse", "albedo": [0.7, 0.7, 0.7]},
                    "ground": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]}},
      "objects": [{"shape": "rectangle", "material": "ground", "scale": 20, "shadow_catcher": )") +
           (catcher ? "true" : "false") + R"(},
                  {"shape": "sphere", "material": "clay", "translation": [0, 1, 0], "scale": 0.5}],
      "lights": [{"type": "directional", "direction": [0.8, -0.6, 0], "irradiance": [3, 3, 3]}],
      "environment": )" +
           environment + "}";
}

const std::string kTransparent = R"({"color": [0.05, 0.05, 0.05], "camera_visible": false})";

float at(const Image& image, int x, int y, const char* channel) { return image.at(x, y, image.channelIndex(channel)); }

TEST(ShadowCatcherRender, TheShadowIsAlphaOverATransparentBackground) {
    const Image image = renderImage(sceneFromJson(sphereOverPlane(true, kTransparent)));
    // The umbra: the sun blocked, only the environment's light left (about 7% of the light).
    for (int y = 14; y < 18; ++y)
        for (int x = 14; x < 18; ++x) {
            EXPECT_GT(at(image, x, y, "A"), 0.8f) << x << ", " << y;
            EXPECT_EQ(at(image, x, y, "R"), 0.0f) << x << ", " << y;
        }
    // Far from the shadow: nothing, in alpha or colour.
    for (int y = 0; y < 32; ++y)
        for (int x = 28; x < 32; ++x) {
            EXPECT_LT(at(image, x, y, "A"), 0.05f) << x << ", " << y;
            EXPECT_EQ(at(image, x, y, "G"), 0.0f) << x << ", " << y;
        }
    // The sphere is there, opaque and lit.
    EXPECT_EQ(at(image, 4, 16, "A"), 1.0f);
    EXPECT_GT(at(image, 4, 16, "R"), 0.05f);
}

TEST(ShadowCatcherRender, TheShadowDarkensABackgroundColour) {
    const Image image = renderImage(
        sceneFromJson(sphereOverPlane(true, R"({"color": [0.05, 0.05, 0.05], "background": [0.2, 0.3, 0.4]})")));
    for (int y = 0; y < 32; ++y)
        for (int x = 28; x < 32; ++x) {
            EXPECT_NEAR(at(image, x, y, "R"), 0.2f, 0.006f) << x << ", " << y;
            EXPECT_NEAR(at(image, x, y, "B"), 0.4f, 0.012f) << x << ", " << y;
        }
    EXPECT_LT(at(image, 16, 16, "B"), 0.4f * 0.2f);
    EXPECT_GT(at(image, 16, 16, "A"), 0.8f);
}

TEST(ShadowCatcherRender, OtherRaysSeeTheCatchersMaterial) {
    // The sphere's pixels, light bounced off the plane included, are those of a plain plane's
    // render to the bit: only camera rays treat the plane differently. Pixels whose every sample
    // hit the sphere are those of albedo 0.7 exactly (a catcher's sample has none).
    const Image caught = renderImage(sceneFromJson(sphereOverPlane(true, kTransparent)));
    const Image plain = renderImage(sceneFromJson(sphereOverPlane(false, kTransparent)));
    int sphere = 0;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
            if (at(caught, x, y, "albedo.R") != 0.7f) continue;
            ++sphere;
            for (const char* channel : {"R", "G", "B", "A"})
                EXPECT_EQ(at(caught, x, y, channel), at(plain, x, y, channel)) << x << ", " << y << " " << channel;
        }
    EXPECT_GT(sphere, 20);
    // And the plain plane is opaque and lit where the catcher shows nothing.
    EXPECT_EQ(at(plain, 30, 16, "A"), 1.0f);
    EXPECT_GT(at(plain, 30, 16, "R"), 0.2f);
}

TEST(ShadowCatcherRender, ALightsOwnPanelCastsNoShadowOnTheCatcher) {
    // A lamp panel hangs between the catcher and the environment: it blocks the sky behind it,
    // but that is no shadow to catch, so with nothing else in the scene the catcher stays
    // wholly transparent (before, every environment sample through the panel left a speck).
    // The camera looks under the panel, so every pixel is the catcher's or the background's.
    const Scene scene = sceneFromJson(R"({
      "camera": {"position": [0, 1, 6], "look_at": [0, 0, 0], "fov": 20},
      "film": {"resolution": [24, 24], "spp": 32},
      "materials": {"ground": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]},
                    "lamp": {"type": "emissive", "radiance": [2, 2, 2]}},
      "objects": [{"shape": "rectangle", "material": "ground", "scale": 20, "shadow_catcher": true},
                  {"shape": "rectangle", "material": "lamp", "translation": [0, 1.5, 0], "scale": 2,
                   "rotation": [1, 0, 0, 0]}],
      "environment": {"color": [0.5, 0.5, 0.5], "camera_visible": false}
    })");
    const Image image = renderImage(scene);
    for (int y = 0; y < 24; ++y)
        for (int x = 0; x < 24; ++x) EXPECT_EQ(at(image, x, y, "A"), 0.0f) << x << ", " << y;
}

TEST(ShadowCatcherRender, AGlowingPartOfTheModelStillCastsItsShadow) {
    // Only a light's own geometry is looked through: a principled material that glows also
    // reflects, so it is part of the model, and its umbra is caught as the clay sphere's is.
    std::string scene = sphereOverPlane(true, kTransparent);
    const std::string clay = R"("clay": {"type": "diffuse", "albedo": [0.7, 0.7, 0.7]})";
    scene.replace(scene.find(clay), clay.size(),
                  R"("clay": {"type": "principled", "base_color": [0.7, 0.7, 0.7], "emission": [0.2, 0.2, 0.2]})");
    const Image image = renderImage(sceneFromJson(scene));
    for (int y = 14; y < 18; ++y)
        for (int x = 14; x < 18; ++x) EXPECT_GT(at(image, x, y, "A"), 0.8f) << x << ", " << y;
}

TEST(ShadowCatcherRender, ImagesAreBitIdenticalAtAnyThreadCountAndWithTheEightLaneKernel) {
    // Lit by an area light, so that the plane's and sphere's diffuse points go to the eight-lane
    // kernel where the processor has it.
    const Scene scene = sceneFromJson(R"({
      "camera": {"position": [0, 4, 4], "look_at": [0, 0, 0]},
      "film": {"resolution": [24, 16], "spp": 8},
      "materials": {"clay": {"type": "diffuse", "albedo": [0.7, 0.7, 0.7]},
                    "ground": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]},
                    "lamp": {"type": "emissive", "radiance": [6, 6, 6]}},
      "objects": [{"shape": "disk", "material": "ground", "scale": 5, "shadow_catcher": true},
                  {"shape": "sphere", "material": "clay", "translation": [0, 0.6, 0], "scale": 0.5},
                  {"shape": "rectangle", "material": "lamp", "translation": [1, 3, 0], "rotation": [1, 0, 0, 0]}],
      "environment": {"color": [0.05, 0.05, 0.05], "camera_visible": false}
    })");
    const Image one = renderImage(scene, 1);
    EXPECT_EQ(one, renderImage(scene, 2));
    const RenderWorld world(scene);
    FrameRenderOptions options = frameOptions(scene);
    options.pathTracer.wideShading = false;
    EXPECT_EQ(one, renderFrame(world, makeCamera(scene), options)->film.toImage());
    // The shadow is there: some pixel of the plane is partly opaque without being the sphere.
    float darkest = 0.0f;
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 24; ++x)
            if (at(one, x, y, "R") == 0.0f) darkest = std::max(darkest, at(one, x, y, "A"));
    EXPECT_GT(darkest, 0.5f);
}

}  // namespace
}  // namespace versor
