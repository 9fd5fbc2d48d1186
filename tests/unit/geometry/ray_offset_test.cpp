#include "renderer/geometry/ray_offset.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "renderer/geometry/instanced_scene.h"
#include "renderer/geometry/shapes.h"

namespace versor {
namespace {

Mat3 rotation(const Vec3& axis, double angle) {
    // Rodrigues: R = I cos a + sin a [k]x + (1 - cos a) k k^T.
    const Vec3 k = normalize(axis);
    const double c = std::cos(angle), s = std::sin(angle), t = 1 - c;
    return Mat3{{{{c + t * k.x * k.x, t * k.x * k.y - s * k.z, t * k.x * k.z + s * k.y},
                  {t * k.y * k.x + s * k.z, c + t * k.y * k.y, t * k.y * k.z - s * k.x},
                  {t * k.z * k.x - s * k.y, t * k.z * k.y + s * k.x, c + t * k.z * k.z}}}};
}

Mat3 uniformScale(double s) { return Mat3{{{{s, 0, 0}, {0, s, 0}, {0, 0, s}}}}; }

// Counts, over many hits on a sphere placed by `worldFromObject`, the rays spawned in each
// direction family that come back to the triangle they left (or, leaving outward from a convex
// object, hit anything at all).
struct SelfHits {
    int normal = 0, grazingOut = 0, inward = 0, grazingIn = 0, samples = 0;
};

// The unit sphere's mesh is centred on `centre` in object space.
SelfHits countSelfHits(const Mat4& worldFromObject, bool offset, const Vec3f& centre = {}) {
    Device device;
    InstancedScene scene(device);
    TriangleMesh sphere = makeSphere();
    for (Vec3f& p : sphere.positions) p = p + centre;
    scene.addInstance(scene.addPrototype(std::move(sphere)), worldFromObject, "sphere");
    scene.commit();
    std::mt19937 rng(1234);
    std::uniform_real_distribution<double> uniform(-1, 1);
    const auto randomUnit = [&] { return normalize(Vec3(uniform(rng), uniform(rng), uniform(rng))); };
    const auto spawn = [&](const Hit& hit, const Vec3f& d) { return offset ? spawnRay(hit, d) : Ray{hit.position, d}; };
    SelfHits count;
    for (int i = 0; i < 2000; ++i) {
        // From outside to inside, in the sphere's object space.
        const Vec3 from = transformPoint(worldFromObject, Vec3(centre) + randomUnit() * 4.0);
        const Vec3 to = transformPoint(worldFromObject, Vec3(centre) + randomUnit() * 0.5);
        const auto hit = scene.intersect({Vec3f(from), Vec3f(to - from)}, 0, 1);
        if (!hit) continue;
        ++count.samples;
        const Vec3f n = hit->geometricNormal;
        const Vec3f tangent = Vec3f(normalize(cross(Vec3(n), randomUnit())));
        const float graze = 1e-3f;
        // Convex: nothing can be hit going out.
        count.normal += scene.intersect(spawn(*hit, n), 0, 1e30f).has_value();
        count.grazingOut += scene.intersect(spawn(*hit, tangent + n * graze), 0, 1e30f).has_value();
        // Going in, the far side (or a neighbour, when grazing) is hit, never the same triangle.
        const auto in = scene.intersect(spawn(*hit, -n), 0, 1e30f);
        count.inward += !in || in->primitive == hit->primitive;
        const auto grazingIn = scene.intersect(spawn(*hit, tangent - n * graze), 0, 1e30f);
        count.grazingIn += !grazingIn || grazingIn->primitive == hit->primitive;
    }
    return count;
}

void expectNoSelfHits(const Mat4& worldFromObject, const Vec3f& centre = {}) {
    const SelfHits c = countSelfHits(worldFromObject, true, centre);
    EXPECT_GT(c.samples, 1900);
    EXPECT_EQ(c.normal, 0);
    EXPECT_EQ(c.grazingOut, 0);
    EXPECT_EQ(c.inward, 0);
    EXPECT_EQ(c.grazingIn, 0);
}

TEST(RayOffset, SpawnedRaysDoNotRehitAUnitSphereAtTheOrigin) { expectNoSelfHits(Mat4::identity()); }

// At the origin, where ulps vanish and the push is a fraction of the coordinates' scale: a
// sphere in millimetres or in kilometres is the unit sphere's case, scaled.
TEST(RayOffset, SpawnedRaysDoNotRehitATinySphereAtTheOrigin) {
    expectNoSelfHits(Mat4::affine(rotation({1, 2, 3}, 0.7) * uniformScale(1e-4), {0, 0, 0}));
}

TEST(RayOffset, SpawnedRaysDoNotRehitAHugeSphereAtTheOrigin) {
    expectNoSelfHits(Mat4::affine(rotation({3, 1, 2}, 0.4) * uniformScale(1e4), {0, 0, 0}));
}

// A sphere modelled far from its object's origin, placed back onto the world origin by its
// translation: its world coordinates are small, but its object-space ones are large, and so
// are the rounding errors of its transformed points and of Embree's rays in its space.
TEST(RayOffset, SpawnedRaysDoNotRehitASphereModelledFarFromItsOrigin) {
    const Mat3 linear = rotation({1, 0, 1}, 0.3) * uniformScale(0.05);
    const Vec3 centre{1000, -600, 300};
    expectNoSelfHits(Mat4::affine(linear, -(linear * centre)), Vec3f(centre));
}

TEST(RayOffset, SpawnedRaysDoNotRehitASmallSphereFarAway) {
    // Far from the origin and small: float rounding of the positions is large relative to the
    // object, the case ulp-scaled offsets exist for.
    expectNoSelfHits(Mat4::affine(rotation({1, 2, 3}, 0.7) * uniformScale(0.01), {1000, -500, 300}));
}

TEST(RayOffset, SpawnedRaysDoNotRehitAStretchedSphere) {
    expectNoSelfHits(Mat4::affine(rotation({0, 1, 1}, 2.0) * Mat3{{{{3, 0, 0}, {0, 0.2, 0}, {0, 0, 1}}}}, {5, 0, -2}));
}

TEST(RayOffset, WithoutTheOffsetRaysDoRehit) {
    // The same test with raw hit points fails for about half the rays of every family, so the
    // tests above do measure the offset.
    const SelfHits c =
        countSelfHits(Mat4::affine(rotation({1, 2, 3}, 0.7) * uniformScale(0.01), {1000, -500, 300}), false);
    EXPECT_GT(c.normal, c.samples / 10);
    EXPECT_GT(c.grazingOut, c.samples / 10);
    EXPECT_GT(c.inward, c.samples / 10);
    EXPECT_GT(c.grazingIn, c.samples / 10);
}

TEST(RayOffset, MovesToTheSideTheRayLeavesBy) {
    const Vec3f n = Vec3f(normalize(Vec3(1, -2, 0.5)));
    for (const Vec3f p : {Vec3f{0, 0, 0}, Vec3f{0.01f, -0.02f, 0}, Vec3f{1, 2, 3}, Vec3f{-1000, 5000, -1e6f}}) {
        const Vec3f out = offsetRayOrigin(p, n, n * 0.1f + Vec3f{0, 0, 1}, 1.0f);
        const Vec3f in = offsetRayOrigin(p, n, -n, 1.0f);
        EXPECT_GT(dot(out - p, n), 0.0f);
        EXPECT_LT(dot(in - p, n), 0.0f);
        // The push is far below the coordinates' scale (at most ~256 ulps).
        EXPECT_LT(length(Vec3(out - p)), 1e-4 + 1e-4 * length(Vec3(p)));
    }
}

// Near the origin the push is the same fraction of the coordinates' scale at every scale: a
// scene in another unit is offset in proportion (the powers of two make it exact).
TEST(RayOffset, NearTheOriginThePushScalesWithTheCoordinates) {
    const Vec3f n = Vec3f(normalize(Vec3(1, -2, 0.5)));
    const Vec3f p{0.001f, -0.002f, 0.0f};
    const Vec3f unit = offsetRayOrigin(p, n, n, 1.0f) - p;
    for (const float k : {0x1p-20f, 0x1p-10f, 0x1p10f, 0x1p20f}) {
        const Vec3f scaled = offsetRayOrigin(p * k, n, n, k) - p * k;
        EXPECT_EQ(scaled.x, unit.x * k);
        EXPECT_EQ(scaled.y, unit.y * k);
        EXPECT_EQ(scaled.z, unit.z * k);
    }
    EXPECT_GT(dot(unit, n), 0.0f);
}

TEST(RayOffset, SpawnRayKeepsTheDirection) {
    Hit hit;
    hit.position = {1, 2, 3};
    hit.geometricNormal = {0, 1, 0};
    const Ray ray = spawnRay(hit, {0.5f, -1, 0});
    EXPECT_EQ(ray.direction, Vec3f(0.5f, -1, 0));
    EXPECT_LT(ray.origin.y, 2.0f);
    EXPECT_EQ(ray.origin.x, 1.0f);
}

}  // namespace
}  // namespace versor
