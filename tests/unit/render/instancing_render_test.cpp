// An object placed by an Embree instance transform renders like the same mesh with its vertices
// moved by that transform: the two-level scene changes where the work happens, not the image.
#include <gtest/gtest.h>

#include <cmath>

#include "renderer/geometry/shapes.h"
#include "tests/unit/render/render_test_support.h"

namespace versor {
namespace {

TEST(InstancingRender, TransformedInstanceMatchesPreTransformedMesh) {
    Scene instanced = test::sceneFromJson(R"({
      "camera": {"position": [0, 1, 4], "look_at": [0, 0.5, 0]},
      "film": {"resolution": [32, 32], "spp": 16},
      "materials": {"white": {"type": "diffuse", "albedo": [0.7, 0.7, 0.7]}},
      "objects": [{"shape": "box", "material": "white", "translation": [0.2, 0.5, -0.1],
                   "rotation": {"axis": [1, 2, 3], "angle": 40}, "scale": [1.5, 0.7, 1]}],
      "lights": [{"type": "directional", "direction": [-1, -3, -2], "irradiance": [2, 2, 2]}],
      "environment": {"color": [0.2, 0.2, 0.2]}
    })");
    Scene flattened = instanced;
    const Mat4 m = toMatrix(instanced.objects[0].worldFromObject.at(0));
    const Mat3 normalMatrix = transpose(inverse(m.linear()));
    TriangleMesh& mesh = flattened.meshes[0].mesh;
    for (Vec3f& p : mesh.positions) p = Vec3f(transformPoint(m, Vec3(p)));
    for (Vec3f& n : mesh.normals) n = Vec3f(normalize(normalMatrix * Vec3(n)));
    flattened.objects[0].worldFromObject = AnimatedTransform::constant(TrsTransform{});

    const Image a = test::renderImage(instanced), b = test::renderImage(flattened);
    ASSERT_EQ(a.channelNames(), b.channelNames());
    // Vertices rounded to float in two different ways move hits by an ulp, which may send the
    // odd path elsewhere: compare the mean, and bound every pixel loosely.
    double sumA = 0, sumB = 0, worst = 0;
    for (std::size_t i = 0; i < a.data().size(); ++i) {
        sumA += a.data()[i];
        sumB += b.data()[i];
        worst = std::max(worst, double(std::abs(a.data()[i] - b.data()[i])));
    }
    EXPECT_NEAR(sumA / sumB, 1.0, 1e-3);
    EXPECT_LT(worst, 0.5);
}

}  // namespace
}  // namespace versor
