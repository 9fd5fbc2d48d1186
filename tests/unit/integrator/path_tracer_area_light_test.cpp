// The path tracer with area lights whose answer is known in closed form: per-point light
// selection, solid-angle sampling and the MIS densities of BSDF-found lights must together stay
// unbiased (a mismatch between sample() and the pdf lookups shows up as a biased mean).
#include <gtest/gtest.h>

#include "tests/unit/render/render_test_support.h"

namespace versor {
namespace {

using test::expectCoveredPixelsNear;
using test::renderImage;
using test::sceneFromJson;

// A diffuse unit sphere inside a box whose 12 triangles all emit L on both sides, seen from
// close by so that it fills the frame. The sphere sees emitters in every direction and the
// emitters reflect nothing, so every pixel is albedo * L at any depth; the light is found by
// both light sampling (12 lights, large solid angles) and BSDF sampling.
std::string sphereInEmissiveBox(int maxDepth) {
    return R"({
      "camera": {"position": [0, 0, 1.8], "look_at": [0, 0, 0], "fov": 24},
      "film": {"resolution": [16, 16], "spp": 16},
      "output": {"aovs": ["variance"]},
      "render": {"max_depth": )" +
           std::to_string(maxDepth) + R"(, "seed": 5},
      "materials": {
        "m": {"type": "diffuse", "albedo": [0.5, 0.8, 0.25]},
        "glow": {"type": "emissive", "radiance": [2, 1, 4], "two_sided": true}
      },
      "objects": [
        {"shape": "sphere", "material": "m"},
        {"shape": "box", "material": "glow", "scale": [5, 4, 6], "translation": [0.3, 0.2, -0.1]}
      ]
    })";
}

TEST(PathTracerAreaLights, SphereInsideAnEmissiveBoxReflectsAlbedoTimesRadiance) {
    for (int depth : {0, 3}) {
        SCOPED_TRACE(depth);
        const Image image = renderImage(sceneFromJson(sphereInEmissiveBox(depth)));
        // The emissive box surrounds the camera: every pixel sees geometry.
        EXPECT_EQ(expectCoveredPixelsNear(image, {1.0f, 0.8f, 1.0f}), image.width() * image.height());
    }
}

}  // namespace
}  // namespace versor
