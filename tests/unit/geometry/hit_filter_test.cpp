// InstancedScene with a HitFilter on a prototype: refused candidates let every kind of query
// through to what lies behind, the filter sees the ray's key, the back-face flag follows
// Hit::geometricNormal's convention under any transform, and unfiltered prototypes never ask.
#include "renderer/geometry/hit_filter.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <vector>

#include "renderer/geometry/instanced_scene.h"
#include "renderer/geometry/shapes.h"

namespace versor {
namespace {

// Refuses what `refuse` says and remembers the last candidate it saw.
template <typename Refuse>
class RecordingFilter final : public HitFilter {
public:
    explicit RecordingFilter(Refuse refuse) : m_refuse(refuse) {}
    bool keeps(const CandidateHit& candidate) const noexcept override {
        ++calls;
        last = candidate;
        return !m_refuse(candidate);
    }
    mutable std::atomic<int> calls{0};
    mutable CandidateHit last;

private:
    Refuse m_refuse;
};

Mat4 translation(const Vec3& t) { return Mat4::affine(Mat3::identity(), t); }

Mat3 rotationX(double radians) {
    const double c = std::cos(radians), s = std::sin(radians);
    return Mat3{{{{1, 0, 0}, {0, c, -s}, {0, s, c}}}};
}

const Vec3f kDown{0, -1, 0};

// A filtered rectangle at y = 1 above an opaque one at y = 0, both facing +y.
struct TwoFloors {
    Device device;
    InstancedScene scene{device};
    InstanceId upper{}, lower{};

    explicit TwoFloors(const HitFilter& filter, const Mat4& upperTransform = translation({0, 1, 0})) {
        const PrototypeId filtered = scene.addPrototype(makeRectangle(), &filter);
        const PrototypeId opaque = scene.addPrototype(makeRectangle());
        upper = scene.addInstance(filtered, upperTransform, "upper");
        lower = scene.addInstance(opaque, Mat4::identity(), "lower");
        scene.commit();
    }
};

TEST(HitFilter, ARefusedHitLetsClosestHitAndShadowQueriesThrough) {
    RecordingFilter filter([](const CandidateHit&) { return true; });
    TwoFloors floors(filter);
    const auto hit = floors.scene.intersect({{0.1f, 5, 0.2f}, kDown}, 0, 100);
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->instance, floors.lower);
    EXPECT_NEAR(hit->t, 5.0f, 1e-5f);
    // Between the floors nothing else occludes: the refused upper floor does not.
    EXPECT_FALSE(floors.scene.occluded({0.1f, 5, 0.2f}, kDown, 4.5f));
    EXPECT_TRUE(floors.scene.occluded({0.1f, 5, 0.2f}, kDown, 5.5f));
    EXPECT_GE(filter.calls.load(), 2);
}

TEST(HitFilter, AKeptHitIsTheClosestAndOccludes) {
    RecordingFilter filter([](const CandidateHit&) { return false; });
    TwoFloors floors(filter);
    const auto hit = floors.scene.intersect({{0.1f, 5, 0.2f}, kDown}, 0, 100);
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->instance, floors.upper);
    EXPECT_TRUE(floors.scene.occluded({0.1f, 5, 0.2f}, kDown, 4.5f));
}

TEST(HitFilter, SeesTheTriangleAndBarycentricsOfTheHitItKeeps) {
    RecordingFilter filter([](const CandidateHit&) { return false; });
    TwoFloors floors(filter);
    const auto hit = floors.scene.intersect({{0.1f, 5, 0.2f}, kDown}, 0, 100);
    ASSERT_TRUE(hit);
    EXPECT_EQ(filter.last.instance, floors.upper);
    EXPECT_EQ(filter.last.primitive, hit->primitive);
    EXPECT_EQ(filter.last.materialSlot, hit->materialSlot);
    EXPECT_EQ(filter.last.barycentrics.x, hit->barycentrics.x);
    EXPECT_EQ(filter.last.barycentrics.y, hit->barycentrics.y);
    EXPECT_FALSE(filter.last.backFace);
}

TEST(HitFilter, CutsTheShapeTheFilterDrawsWithinATriangle) {
    // Refuses the half of each triangle nearer its first vertex: the same line cuts
    // closest-hit and shadow queries.
    RecordingFilter filter([](const CandidateHit& c) { return c.barycentrics.x + c.barycentrics.y < 0.5f; });
    TwoFloors floors(filter);
    int kept = 0, refused = 0;
    for (int i = 0; i < 16; ++i)
        for (int j = 0; j < 16; ++j) {
            const Vec3f origin{-0.47f + 0.06f * i, 5, -0.47f + 0.06f * j};
            const auto hit = floors.scene.intersect({origin, kDown}, 0, 100);
            ASSERT_TRUE(hit);
            const bool upper = hit->instance == floors.upper;
            EXPECT_EQ(floors.scene.occluded(origin, kDown, 4.5f), upper);
            if (upper) {
                EXPECT_GE(hit->barycentrics.x + hit->barycentrics.y, 0.5f);
                ++kept;
            } else {
                ++refused;
            }
        }
    EXPECT_GT(kept, 50);
    EXPECT_GT(refused, 50);
}

TEST(HitFilter, SeesEachQuerysRayKey) {
    RecordingFilter filter([](const CandidateHit&) { return false; });
    TwoFloors floors(filter);
    floors.scene.intersect({{0.1f, 5, 0.2f}, kDown}, 0, 100, RayKey{0x123456789abcdefULL, 7, 4});
    EXPECT_EQ(filter.last.key.pixel, 0x123456789abcdefULL);
    EXPECT_EQ(filter.last.key.sample, 7u);
    EXPECT_EQ(filter.last.key.segment, 4u);
    floors.scene.occluded({0.1f, 5, 0.2f}, kDown, 100, 0.0f, RayKey{99, 3, 5});
    EXPECT_EQ(filter.last.key.pixel, 99u);
    EXPECT_EQ(filter.last.key.sample, 3u);
    EXPECT_EQ(filter.last.key.segment, 5u);
    // A coherent query's rays are consecutive samples: ray 2 is sample 12 + 2.
    const std::vector<Ray> rays = {{{0.1f, 5, 0.2f}, kDown}, {{0.1f, 5, 0.2f}, kDown}, {{0.3f, 5, 0.1f}, kDown}};
    std::vector<std::optional<Hit>> hits(3);
    floors.scene.intersectCoherent(rays, hits, RayKey{77, 12, 0});
    EXPECT_EQ(filter.last.key.pixel, 77u);
    EXPECT_GE(filter.last.key.sample, 12u);
    EXPECT_LE(filter.last.key.sample, 14u);
}

TEST(HitFilter, TheCoherentQueryKeysEveryRayBySample) {
    // Refuses even samples: of four identical camera rays, the even ones reach the lower floor.
    RecordingFilter filter([](const CandidateHit& c) { return c.key.sample % 2 == 0; });
    TwoFloors floors(filter);
    const std::vector<Ray> rays(4, Ray{{0.1f, 5, 0.2f}, kDown});
    std::vector<std::optional<Hit>> hits(4);
    floors.scene.intersectCoherent(rays, hits, RayKey{1, 10, 0});
    for (std::size_t i = 0; i < 4; ++i) {
        ASSERT_TRUE(hits[i]);
        EXPECT_EQ(hits[i]->instance, i % 2 == 0 ? floors.lower : floors.upper) << "ray " << i;
    }
}

TEST(HitFilter, BackFaceMeansTheSideOppositeHitsGeometricNormalUnderAnyTransform) {
    RecordingFilter filter([](const CandidateHit&) { return false; });
    // Turned by 120 degrees about x and mirrored in z: Embree passes the filter the ray in the
    // instance's object space.
    const Mat3 mirror{{{{1, 0, 0}, {0, 1, 0}, {0, 0, -1}}}};
    TwoFloors floors(filter, Mat4::affine(rotationX(2.0944) * mirror, {0, 1, 0}));
    for (const Vec3f direction : {Vec3f{0, -1, 0.1f}, Vec3f{0.05f, 1, -0.2f}, Vec3f{0, 0.5f, 1}, Vec3f{0, -0.5f, -1}}) {
        const Vec3f origin = Vec3f{0, 1, 0} - direction * 0.5f;
        const auto hit = floors.scene.intersect({origin, direction}, 0, 100);
        ASSERT_TRUE(hit);
        ASSERT_EQ(hit->instance, floors.upper);
        EXPECT_EQ(filter.last.backFace, dot(direction, hit->geometricNormal) > 0.0f)
            << direction.x << " " << direction.y << " " << direction.z;
    }
}

TEST(HitFilter, UnfilteredPrototypesNeverAsk) {
    RecordingFilter filter([](const CandidateHit&) { return false; });
    TwoFloors floors(filter);
    floors.scene.intersect({{3, 5, 0}, kDown}, 0, 100);              // misses both floors
    floors.scene.intersect({{0.1f, -5, 0.2f}, {0, 1, 0}}, 0, 4.5f);  // reaches only the lower one
    EXPECT_EQ(filter.calls.load(), 0);
}

}  // namespace
}  // namespace versor
