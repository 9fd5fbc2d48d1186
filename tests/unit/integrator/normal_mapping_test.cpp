// The normal a normal map gives: x along the tangent, y along the bitangent (increasing v, by
// the handedness), z along the normal, glTF's scale on x and y, and bent only where the view's
// mirror reflection would go below the surface.
#include <gtest/gtest.h>

#include <cmath>

#include "renderer/integrator/normal_mapping.h"

namespace versor {
namespace {

void expectNear(const Vec3f& a, const Vec3f& b, float tolerance = 1e-6f) {
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
    EXPECT_NEAR(a.z, b.z, tolerance);
}

const Vec3f kUp{0, 0, 1};
const Vec3f kOverhead{0, 0, 1};  // wo straight down onto the surface

TEST(NormalMapping, TexelsDecodeAsGltfsWithTheScaleOnXAndY) {
    expectNear(tangentSpaceNormal({0.5f, 0.5f, 1.0f}, 1.0f), {0, 0, 1});
    expectNear(tangentSpaceNormal({1.0f, 0.25f, 0.5f}, 2.0f), {2.0f, -1.0f, 0.0f});
}

TEST(NormalMapping, XFollowsTheTangentAndYTheBitangentOfEitherHandedness) {
    const Vec3f mapped{0.6f, 0.0f, 0.8f};
    // Tangent +x, normal +z: cross(n, t) = +y.
    expectNear(mappedShadingNormal(kUp, kUp, kOverhead, {{1, 0, 0}, 1.0f}, mapped), {0.6f, 0, 0.8f});
    expectNear(mappedShadingNormal(kUp, kUp, kOverhead, {{1, 0, 0}, 1.0f}, {0, 0.6f, 0.8f}), {0, 0.6f, 0.8f});
    expectNear(mappedShadingNormal(kUp, kUp, kOverhead, {{1, 0, 0}, -1.0f}, {0, 0.6f, 0.8f}), {0, -0.6f, 0.8f});
    // An interpolated tangent shorter than unit (as between vertices) keeps its length: x
    // counts for less against z, as MikkTSpace's bakers interpolate it.
    const Vec3f shorter = mappedShadingNormal(kUp, kUp, kOverhead, {{0.5f, 0, 0}, 1.0f}, mapped);
    expectNear(shorter, normalize(Vec3f{0.3f, 0, 0.8f}));
}

TEST(NormalMapping, AFlatTexelKeepsTheInterpolatedNormal) {
    const Vec3f n = normalize(Vec3f{0.1f, 0.2f, 1.0f});
    const Vec3f tangent = normalize(cross(Vec3f{0, 1, 0}, n));
    expectNear(mappedShadingNormal(n, kUp, kOverhead, {tangent, 1.0f}, {0, 0, 1}), n);
}

// Seen at a grazing angle from +x, a normal tilted away from the viewer (towards -x) reflects the
// view into the surface; it is bent just enough that the reflection clears it, in the plane of
// the normal and the geometric normal. Seen from the other side (the back face), the same holds
// mirrored, and the result stays in the geometric normal's hemisphere.
TEST(NormalMapping, BendsTowardsTheGeometricNormalOnlyWhereTheReflectionWouldGoBelow) {
    const Vec3f wo = normalize(Vec3f{1.0f, 0.0f, 0.2f});
    const Vec3f mapped{-0.6f, 0.0f, 0.8f};
    const Vec3f n = mappedShadingNormal(kUp, kUp, wo, {{1, 0, 0}, 1.0f}, mapped);
    EXPECT_NEAR(n.y, 0.0f, 1e-6f);
    EXPECT_NEAR(length(n), 1.0f, 1e-5f);
    EXPECT_GT(n.z, 0.8f) << "bent towards the geometric normal";
    const Vec3f reflected = n * (2.0f * dot(n, wo)) - wo;
    EXPECT_NEAR(reflected.z, 0.01f, 1e-4f) << "the reflection just clears the surface";
    // Tilted towards the viewer, nothing to bend.
    expectNear(mappedShadingNormal(kUp, kUp, wo, {{1, 0, 0}, 1.0f}, {0.6f, 0, 0.8f}), {0.6f, 0, 0.8f});
    // From below: wo on the back side, the same bend mirrored; returned on the front side.
    const Vec3f below{wo.x, wo.y, -wo.z};
    const Vec3f back = mappedShadingNormal(kUp, kUp, below, {{1, 0, 0}, 1.0f}, {0.6f, 0, 0.8f});
    EXPECT_GT(back.z, 0.0f);
    const Vec3f backReflected = -back * (2.0f * dot(-back, below)) - below;
    EXPECT_NEAR(backReflected.z, -0.01f, 1e-4f);
}

TEST(NormalMapping, AZeroMappedNormalKeepsTheInterpolatedOne) {
    expectNear(mappedShadingNormal(kUp, kUp, kOverhead, {{1, 0, 0}, 1.0f}, {0, 0, 0}), kUp);
}

}  // namespace
}  // namespace versor
