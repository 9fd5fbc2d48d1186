// Moving instances: Embree's interpolation of motion steps against our own slerp/lerp of the
// same steps, hit reconstruction at the ray's time, visibility, and the errors for steps that
// cannot be traced.
#include "renderer/geometry/instanced_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "renderer/core/error.h"
#include "renderer/geometry/shapes.h"
#include "renderer/math/quaternion_interpolation.h"
#include "tests/unit/core/expect_error.h"

namespace versor {
namespace {

// Embree evaluates the slerp in float with a polynomial acos (error up to 1.4e-6 radians in
// half the angle, so 2.8e-6 in the rotation) and rounds the matrix to float. Matrix entries of
// these unit-scale rotations may then differ from our double evaluation by up to ~3e-6, points
// within 2 units of the origin by twice that (measured here: 6e-7 in the matrix, 9e-7 in
// positions, 1.4e-6 in distances, 8e-7 in normals).
constexpr double kMatrixTolerance = 4e-6;
constexpr float kDistanceTolerance = 6e-6f;
constexpr float kNormalTolerance = 4e-6f;

TrsTransform trs(const Vec3& t, const Vec3& axis, double degrees, const Vec3& s) {
    return {t, quaternionFromAxisAngleDegrees(axis, degrees), s};
}

// Our interpolation of uniform steps at `time`: the segment and fraction Embree uses, then slerp
// of the rotation on the shorter arc and lerp of translation and scale; the pivot is fixed.
TrsTransform interpolate(const std::vector<TrsTransform>& steps, double time) {
    const double segments = double(steps.size() - 1);
    const double segment = std::min(std::floor(time * segments), segments - 1);
    const double f = time * segments - segment;
    const TrsTransform& a = steps[std::size_t(segment)];
    const TrsTransform& b = steps[std::size_t(segment) + 1];
    return {(1 - f) * a.translation + f * b.translation, slerp(a.rotation, b.rotation, f),
            (1 - f) * a.scale + f * b.scale, a.pivot};
}

void expectMatrixNear(const Mat4& a, const Mat4& b, double tolerance, const std::string& what) {
    for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 4; ++col)
            EXPECT_NEAR(a.m[row][col], b.m[row][col], tolerance) << what << ", entry [" << row << "][" << col << "]";
}

using test::expectErrorContaining;

// A turn about a tilted axis with translation and a growing, anisotropic scale; the steps are
// 10 degrees apart (Embree's true slerp) except the last pair, 2 degrees apart (its nlerp).
std::vector<TrsTransform> tumblingSteps() {
    const Vec3 axis{1, 2, 0.5};
    return {trs({-1.0, 0.2, 0.0}, axis, 0, {1.0, 1.0, 1.0}), trs({-0.4, 0.3, 0.1}, axis, 10, {1.2, 0.9, 1.0}),
            trs({0.2, 0.2, 0.3}, axis, 20, {1.4, 0.8, 1.1}), trs({0.5, 0.1, 0.3}, axis, 22, {1.5, 0.8, 1.1})};
}

TEST(MotionInstance, EmbreeInterpolatesStepsAsOurSlerpAndLerp) {
    Device device;
    InstancedScene scene(device);
    const InstanceId id = scene.addInstance(scene.addPrototype(makeBox()), Mat4::identity(), "tumbler");
    const std::vector<TrsTransform> steps = tumblingSteps();
    scene.setInstanceMotion(id, steps);
    scene.commit();
    ASSERT_TRUE(scene.isMoving(id));
    for (const double t : {0.0, 1.0 / 3, 0.1, 0.25, 0.5, 0.61, 0.9, 0.97, 1.0}) {
        const Mat4 expected = toMatrix(interpolate(steps, t));
        expectMatrixNear(scene.worldFromObjectAt(id, float(t)), expected, kMatrixTolerance,
                         "time " + std::to_string(t));
    }
    // At the steps themselves the interpolation returns the step (rounded to float).
    for (std::size_t k = 0; k < steps.size(); ++k)
        expectMatrixNear(scene.worldFromObjectAt(id, float(double(k) / 3)), toMatrix(steps[k]), 1e-6,
                         "step " + std::to_string(k));
    EXPECT_EQ(scene.worldFromObject(id), toMatrix(steps[0]));
}

TEST(MotionInstance, EmbreeTurnsAndScalesAboutThePivot) {
    Device device;
    InstancedScene scene(device);
    const InstanceId id = scene.addInstance(scene.addPrototype(makeBox()), Mat4::identity(), "pivoted");
    std::vector<TrsTransform> steps = tumblingSteps();
    for (TrsTransform& step : steps) step.pivot = {0.75, -0.5, 1.25};
    scene.setInstanceMotion(id, steps);
    scene.commit();
    for (const double t : {0.0, 0.1, 0.25, 0.5, 0.61, 0.9, 1.0}) {
        const Mat4 expected = toMatrix(interpolate(steps, t));
        // The pivot's lever arm (|p| about 1.6) scales the rotation's float error into positions.
        expectMatrixNear(scene.worldFromObjectAt(id, float(t)), expected, 2 * kMatrixTolerance,
                         "time " + std::to_string(t));
        // Once it has turned and grown, the same motion without the pivot is far from that.
        TrsTransform unpivoted = interpolate(steps, t);
        unpivoted.pivot = {0, 0, 0};
        if (t >= 0.25) {
            EXPECT_GT(length(toMatrix(unpivoted).translation() - expected.translation()), 0.05) << "time " << t;
        }
    }
    // A pivot that moves between steps is not what Embree's one shift can express.
    steps[2].pivot.x += 1;
    expectErrorContaining([&] { scene.setInstanceMotion(id, steps); },
                          "instance \"pivoted\", motion step 2 of 4: pivot [1.75, -0.5, 1.25] differs from step 1's");
}

TEST(MotionInstance, HitAtTimeMatchesStaticInstanceAtTheInterpolatedTransform) {
    Device device;
    InstancedScene moving(device);
    const PrototypeId sphere = moving.addPrototype(makeSphere());
    const InstanceId id = moving.addInstance(sphere, Mat4::identity(), "tumbler");
    const std::vector<TrsTransform> steps = tumblingSteps();
    moving.setInstanceMotion(id, steps);
    moving.commit();
    EXPECT_EQ(moving.prototypeBuildCount(), 1u);

    InstancedScene still(device);
    const InstanceId stillId = still.addInstance(still.addPrototype(makeSphere()), Mat4::identity(), "still");
    int hits = 0;
    for (const float t : {0.0f, 0.15f, 0.4f, 0.5f, 0.8f, 0.95f, 1.0f}) {
        still.setInstanceTransform(stillId, toMatrix(interpolate(steps, t)));
        still.commit();
        for (int i = 0; i < 25; ++i) {
            // A fan of rays from the side, all aimed near the object's path.
            const Vec3f origin{-0.3f + 0.1f * float(i % 5), 0.3f + 0.1f * float(i / 5) - 0.2f, 6.0f};
            const Ray ray{origin, Vec3f{0.02f * float(i % 3), -0.01f, -1.0f}, t};
            const auto a = moving.intersect(ray, 0, 100);
            const auto b = still.intersect({ray.origin, ray.direction}, 0, 100);
            ASSERT_EQ(a.has_value(), b.has_value()) << "time " << t << ", ray " << i;
            if (!a) continue;
            ++hits;
            EXPECT_EQ(a->primitive, b->primitive) << "time " << t << ", ray " << i;
            EXPECT_NEAR(a->t, b->t, kDistanceTolerance) << "time " << t << ", ray " << i;
            for (int c = 0; c < 3; ++c) {
                EXPECT_NEAR(a->position[c], b->position[c], kDistanceTolerance) << "time " << t << ", ray " << i;
                EXPECT_NEAR(a->geometricNormal[c], b->geometricNormal[c], kNormalTolerance)
                    << "time " << t << ", ray " << i;
                EXPECT_NEAR(a->shadingNormal[c], b->shadingNormal[c], kNormalTolerance)
                    << "time " << t << ", ray " << i;
            }
            // The reconstructed point lies where the ray met the surface Embree hit.
            const Vec3f alongRay = ray.origin + ray.direction * a->t;
            EXPECT_LT(length(alongRay - a->position), 1e-4f) << "time " << t << ", ray " << i;
        }
    }
    EXPECT_GT(hits, 100);
    EXPECT_EQ(moving.prototypeBuildCount(), 1u);
}

TEST(MotionInstance, ShadowRaysSeeTheObjectWhereItIsAtTheirTime) {
    Device device;
    InstancedScene scene(device);
    const InstanceId id = scene.addInstance(scene.addPrototype(makeBox()), Mat4::identity(), "slider");
    // Slides from x = -2 to x = 2: above the origin only around the middle of the shutter.
    scene.setInstanceMotion(id, std::vector<TrsTransform>{{{-2, 0, 0}}, {{2, 0, 0}}});
    scene.commit();
    const Vec3f origin{0, 0, 5}, down{0, 0, -1};
    EXPECT_FALSE(scene.occluded(origin, down, 10, 0.0f));
    EXPECT_TRUE(scene.occluded(origin, down, 10, 0.5f));
    EXPECT_FALSE(scene.occluded(origin, down, 10, 1.0f));
    EXPECT_FALSE(scene.intersect({origin, down, 0.2f}, 0, 10));
    const auto hit = scene.intersect({{1, 0, 5}, down, 0.75f}, 0, 10);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->t, 4.5f, 1e-5f);
    // Embree's bounds cover the whole slide.
    const Bounds3f b = scene.bounds();
    EXPECT_LE(b.lower.x, -2.5f);
    EXPECT_GE(b.upper.x, 2.5f);
}

TEST(MotionInstance, StaticInstancesIgnoreTheRayTime) {
    Device device;
    InstancedScene scene(device);
    scene.addInstance(scene.addPrototype(makeSphere()), toMatrix(trs({0.1, -0.2, 0.3}, {0, 1, 1}, 35, {1, 2, 0.5})),
                      "still");
    scene.commit();
    for (int i = 0; i < 50; ++i) {
        const Vec3f origin{-0.5f + 0.02f * float(i), 0.3f, 5};
        const auto atOpen = scene.intersect({origin, {0, -0.1f, -1}}, 0, 100);
        ASSERT_TRUE(atOpen) << "ray " << i;
        for (const float t : {0.3f, 1.0f}) {
            const auto later = scene.intersect({origin, {0, -0.1f, -1}, t}, 0, 100);
            ASSERT_TRUE(later);
            // Bit for bit: without motion the time changes nothing.
            EXPECT_EQ(later->t, atOpen->t);
            EXPECT_EQ(later->position, atOpen->position);
            EXPECT_EQ(later->geometricNormal, atOpen->geometricNormal);
            EXPECT_EQ(later->shadingNormal, atOpen->shadingNormal);
        }
    }
}

TEST(MotionInstance, SetInstanceTransformMakesAMovingInstanceStaticAgain) {
    Device device;
    InstancedScene scene(device);
    const InstanceId id = scene.addInstance(scene.addPrototype(makeBox()), Mat4::identity(), "box");
    scene.setInstanceMotion(id, std::vector<TrsTransform>{{{-2, 0, 0}}, {{2, 0, 0}}});
    scene.commit();
    const Mat4 placed = toMatrix(trs({3, 0, 0}, {0, 0, 1}, 0, {1, 1, 1}));
    scene.setInstanceTransform(id, placed);
    scene.commit();
    EXPECT_FALSE(scene.isMoving(id));
    EXPECT_TRUE(scene.motionSteps(id).empty());
    EXPECT_EQ(scene.worldFromObjectAt(id, 0.5f), placed);
    for (const float t : {0.0f, 0.5f, 1.0f}) {
        const auto hit = scene.intersect({{3, 0, 5}, {0, 0, -1}, t}, 0, 10);
        ASSERT_TRUE(hit) << "time " << t;
        EXPECT_EQ(hit->t, 4.5f);
        EXPECT_FALSE(scene.intersect({{0, 0, 5}, {0, 0, -1}, t}, 0, 10)) << "time " << t;
    }
}

TEST(MotionInstance, MirroredStepsKeepNormalsOutward) {
    Device device;
    InstancedScene scene(device);
    const InstanceId id = scene.addInstance(scene.addPrototype(makeSphere()), Mat4::identity(), "mirror");
    scene.setInstanceMotion(id, std::vector<TrsTransform>{trs({0, 0, 0}, {0, 1, 0}, 0, {-1, 1, 1}),
                                                          trs({0.5, 0, 0}, {0, 1, 0}, 12, {-1.2, 1, 0.8})});
    scene.commit();
    for (const float t : {0.0f, 0.3f, 1.0f}) {
        const Vec3 centre = transformPoint(scene.worldFromObjectAt(id, t), {0, 0, 0});
        for (const Vec3f& d : {Vec3f{0, 0, -1}, Vec3f{-1, 0, 0}, Vec3f{0, -1, 0}}) {
            const Vec3f origin = Vec3f(centre) - d * 5.0f;
            const auto hit = scene.intersect({origin, d, t}, 0, 10);
            ASSERT_TRUE(hit) << "time " << t;
            const Vec3 outward = Vec3(hit->position) - centre;
            EXPECT_GT(dot(Vec3(hit->geometricNormal), outward), 0) << "time " << t;
            EXPECT_GT(dot(Vec3(hit->shadingNormal), outward), 0) << "time " << t;
            EXPECT_LT(dot(hit->geometricNormal, d), 0.0f) << "the ray arrives at the front face";
        }
    }
}

TEST(MotionInstance, HiddenInstanceIsNeverHitUntilShown) {
    Device device;
    InstancedScene scene(device);
    const InstanceId id = scene.addInstance(scene.addPrototype(makeBox()), Mat4::identity(), "ghost");
    scene.commit();
    const Ray ray{{0, 0, 5}, {0, 0, -1}};
    ASSERT_TRUE(scene.intersect(ray, 0, 10));
    scene.setInstanceVisible(id, false);
    EXPECT_THROW(scene.intersect(ray, 0, 10), Error) << "hiding needs a commit";
    scene.commit();
    EXPECT_FALSE(scene.isVisible(id));
    EXPECT_FALSE(scene.intersect(ray, 0, 10));
    EXPECT_FALSE(scene.occluded(ray.origin, ray.direction, 10));
    // A hidden instance still takes transforms, and shows them once visible again.
    scene.setInstanceTransform(id, toMatrix(trs({1, 0, 0}, {0, 0, 1}, 0, {1, 1, 1})));
    scene.commit();
    EXPECT_FALSE(scene.intersect({{1, 0, 5}, {0, 0, -1}}, 0, 10));
    scene.setInstanceVisible(id, true);
    scene.commit();
    EXPECT_TRUE(scene.isVisible(id));
    EXPECT_TRUE(scene.intersect({{1, 0, 5}, {0, 0, -1}}, 0, 10));
    EXPECT_TRUE(scene.occluded({1, 0, 5}, {0, 0, -1}, 10));
    EXPECT_EQ(scene.prototypeBuildCount(), 1u);
}

TEST(MotionInstance, RaysOutsideTheShutterAreUntraceable) {
    Device device;
    InstancedScene scene(device);
    scene.addInstance(scene.addPrototype(makeBox()), Mat4::identity(), "box");
    scene.commit();
    const Vec3f origin{0, 0, 5}, down{0, 0, -1};
    for (const float t :
         {-0.01f, 1.01f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
        EXPECT_FALSE(scene.intersect({origin, down, t}, 0, 10)) << "time " << t;
        EXPECT_FALSE(scene.occluded(origin, down, 10, t)) << "time " << t;
    }
    EXPECT_EQ(scene.invalidRayCount(), 8u);
}

TEST(MotionInstance, UntraceableStepsAreErrorsNamingTheInstanceAndStep) {
    Device device;
    InstancedScene scene(device);
    const InstanceId id = scene.addInstance(scene.addPrototype(makeBox()), Mat4::identity(), "crate");
    scene.commit();
    const TrsTransform ok{};
    const auto withScale = [](const Vec3& s) { return TrsTransform{{0, 0, 0}, Quaternion::identity(), s}; };
    expectErrorContaining(
        [&] {
            scene.setInstanceMotion(id, std::vector<TrsTransform>{ok, withScale({1, 0, 1})});
        },
        "instance \"crate\", motion step 1 of 2: transform is singular");
    expectErrorContaining(
        [&] {
            scene.setInstanceMotion(id, std::vector<TrsTransform>{ok, ok, withScale({1, -1, 1})});
        },
        "instance \"crate\", motion step 2 of 3: scale y changes sign");
    TrsTransform zeroRotation;
    zeroRotation.rotation = {0, 0, 0, 0};
    expectErrorContaining(
        [&] {
            scene.setInstanceMotion(id, std::vector<TrsTransform>{zeroRotation, ok});
        },
        "instance \"crate\", motion step 0 of 2: rotation");
    TrsTransform far;
    far.translation.x = std::numeric_limits<double>::infinity();
    expectErrorContaining(
        [&] {
            scene.setInstanceMotion(id, std::vector<TrsTransform>{ok, far});
        },
        "motion step 1 of 2: transform entry [0][3] is inf");
    TrsTransform halfTurn;
    halfTurn.rotation = quaternionFromAxisAngleDegrees({0, 0, 1}, 180);
    expectErrorContaining([&] { scene.setInstanceMotion(id, std::vector<TrsTransform>{ok, halfTurn}); }, "half turn");
    expectErrorContaining([&] { scene.setInstanceMotion(id, std::vector<TrsTransform>{ok}); },
                          "instance \"crate\": motion needs 2 to 129 time steps, found 1");
    expectErrorContaining([&] { scene.setInstanceMotion(id, std::vector<TrsTransform>(130)); }, "found 130");
    // None of the failed calls changed the instance, and the scene is still committed.
    EXPECT_FALSE(scene.isMoving(id));
    EXPECT_TRUE(scene.intersect({{0, 0, 5}, {0, 0, -1}, 0.5f}, 0, 10));
    // 129 steps and turns just short of a half turn are fine.
    EXPECT_NO_THROW(scene.setInstanceMotion(id, std::vector<TrsTransform>(129)));
    TrsTransform nearlyHalf;
    nearlyHalf.rotation = quaternionFromAxisAngleDegrees({0, 0, 1}, 170);
    EXPECT_NO_THROW(scene.setInstanceMotion(id, std::vector<TrsTransform>{ok, nearlyHalf}));
}

TEST(MotionInstance, StepsAreNormalizedAndSignChained) {
    Device device;
    InstancedScene scene(device);
    const InstanceId id = scene.addInstance(scene.addPrototype(makeBox()), Mat4::identity(), "box");
    const Quaternion q0 = quaternionFromAxisAngleDegrees({0, 1, 0}, 10);
    const Quaternion q1 = quaternionFromAxisAngleDegrees({0, 1, 0}, 20);
    // The second key given as -2 q1: the same rotation, not unit, on the far hemisphere.
    scene.setInstanceMotion(id, std::vector<TrsTransform>{{{}, q0, {1, 1, 1}}, {{}, -2.0 * q1, {1, 1, 1}}});
    scene.commit();
    const std::span<const TrsTransform> steps = scene.motionSteps(id);
    ASSERT_EQ(steps.size(), 2u);
    EXPECT_NEAR(steps[1].rotation.y, q1.y, 1e-15);
    EXPECT_NEAR(steps[1].rotation.w, q1.w, 1e-15);
    // Halfway is 15 degrees, not the long way round.
    const Mat4 expected = toMatrix({{}, quaternionFromAxisAngleDegrees({0, 1, 0}, 15), {1, 1, 1}});
    expectMatrixNear(scene.worldFromObjectAt(id, 0.5f), expected, kMatrixTolerance, "halfway");
}

}  // namespace
}  // namespace versor
