// The eight-lane diffuse shading must be a faster way to the same image: frames rendered with
// it and without it must agree to the bit, in every channel, on scenes where it shades most
// points (the Cornell box) and where its paths mix with glass and metal ones and its lights are
// many unequal triangles, two-sided ones among them. Scenes with sphere or disk lights, which
// it does not sample, it leaves to the scalar shading.
#include <gtest/gtest.h>

#include <cstring>

#include "renderer/integrator/wide_diffuse_shading.h"
#include "renderer/lights/light_sampler.h"
#include "tests/unit/render/render_test_support.h"

namespace versor {
namespace {

using test::sceneFromJson;

// The frame with and without the wide shading; fails the test unless the wide kernel can shade
// this scene's lights, so that no comparison passes by both renders being scalar.
void expectSameImageWithAndWithoutWideShading(const Scene& scene) {
    if (!wideShadingSupported()) GTEST_SKIP() << "this processor has no AVX2: the wide shading never runs";
    const RenderWorld world(scene);
    ASSERT_TRUE(WideAreaLights::from(LightSampler(world.gatherLights())).has_value())
        << "the scene's lights are not ones the wide kernel samples";
    FrameRenderOptions options = frameOptions(scene);
    options.threads = 2;
    options.aovs = {true, true, true, true};
    options.pathTracer.wideShading = true;
    const Image wide = renderFrame(world, makeCamera(scene), options)->film.toImage();
    options.pathTracer.wideShading = false;
    const Image scalar = renderFrame(world, makeCamera(scene), options)->film.toImage();

    ASSERT_EQ(wide.channelNames(), scalar.channelNames());
    ASSERT_EQ(wide.data().size(), scalar.data().size());
    int differing = 0, lit = 0;
    const int red = wide.channelIndex("R");
    for (int y = 0; y < wide.height(); ++y)
        for (int x = 0; x < wide.width(); ++x) {
            const auto a = wide.pixel(x, y), b = scalar.pixel(x, y);
            differing += std::memcmp(a.data(), b.data(), a.size_bytes()) != 0;
            lit += wide.at(x, y, red) > 0.0f;
        }
    EXPECT_EQ(differing, 0) << "pixels of " << wide.width() * wide.height();
    // A black frame would agree trivially.
    EXPECT_GT(lit, wide.width() * wide.height() / 2);
}

TEST(WideDiffuseShading, CornellBoxIsBitIdenticalToScalarShading) {
    Scene scene = loadScene(std::string(VERSOR_SOURCE_DIR) + "/scenes/cornell-box.json");
    scene.output.width = 40;
    scene.output.height = 40;
    scene.output.samplesPerPixel = 100;  // one bundle of 64 paths and one of 36 per pixel
    expectSameImageWithAndWithoutWideShading(scene);
}

// Diffuse spheres (smooth normals, so shading and geometric normals differ) beside glass and
// metal, a floor, and as lights a two-sided emissive sphere (hundreds of unequal triangles:
// chosen by power, with aliases) and a one-sided rectangle, seen from inside and outside.
TEST(WideDiffuseShading, MixedMaterialsAndManyUnequalLightsAreBitIdenticalToScalarShading) {
    const Scene scene = sceneFromJson(R"({
      "camera": {"position": [0, 1.2, 4], "look_at": [0, 0.5, 0], "fov": 45},
      "film": {"resolution": [40, 30], "spp": 24},
      "render": {"max_depth": 6, "seed": 11},
      "materials": {
        "clay": {"type": "diffuse", "albedo": [0.7, 0.5, 0.3]},
        "black": {"type": "diffuse", "albedo": [0, 0, 0]},
        "steel": {"type": "conductor", "color": [0.9, 0.9, 0.95], "roughness": 0.3},
        "glass": {"type": "dielectric", "ior": 1.5},
        "bulb": {"type": "emissive", "radiance": [6, 5, 4], "two_sided": true},
        "panel": {"type": "emissive", "radiance": [2, 2, 3]}
      },
      "objects": [
        {"shape": "rectangle", "material": "clay", "scale": [8, 1, 8]},
        {"shape": "sphere", "material": "clay", "scale": 0.5, "translation": [-1, 0.5, 0]},
        {"shape": "sphere", "material": "steel", "scale": 0.5, "translation": [0, 0.5, -0.5]},
        {"shape": "sphere", "material": "glass", "scale": 0.5, "translation": [1, 0.5, 0]},
        {"shape": "box", "material": "black", "scale": 0.3, "translation": [0.4, 0.15, 1]},
        {"shape": "sphere", "material": "bulb", "scale": 0.3, "translation": [0.5, 2, 0.5]},
        {"shape": "rectangle", "material": "panel", "scale": [1, 1, 1], "translation": [-1, 2.5, 0],
         "rotation": {"axis": [1, 0, 0], "angle": 180}}
      ]
    })");
    expectSameImageWithAndWithoutWideShading(scene);
}

TEST(WideDiffuseShading, LeavesScenesWithSphereOrDiskLightsToScalarShading) {
    // The kernel samples triangles alone; with a sphere or disk light among them (chosen by
    // power, as the kernel chooses) it must decline, or it would never sample those.
    LightSet set;
    EmissiveTriangle t;
    t.p0 = {0, 1, 0};
    t.p1 = {1, 1, 0};
    t.p2 = {0, 1, 1};
    t.radiance = {1, 1, 1};
    set.triangles.push_back(t);
    ASSERT_TRUE(WideAreaLights::from(LightSampler(set, LightSamplerSettings{0})).has_value());
    set.sphereLights.push_back(SphereLight({0, 2, 0}, 0.5f, {1, 1, 1}));
    EXPECT_FALSE(WideAreaLights::from(LightSampler(set, LightSamplerSettings{0})).has_value());
    set.sphereLights.clear();
    set.diskLights.push_back(DiskLight({0, 2, 0}, {0, -1, 0}, 0.5f, {1, 1, 1}));
    EXPECT_FALSE(WideAreaLights::from(LightSampler(set, LightSamplerSettings{0})).has_value());
}

}  // namespace
}  // namespace versor
