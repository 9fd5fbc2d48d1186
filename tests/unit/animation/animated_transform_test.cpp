// AnimatedTransform against Imath's slerp and T*R*S, and motionSteps: step counts for turns,
// excursions within the shutter, the step cap, constants, and exact step times.
#include "renderer/animation/animated_transform.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <vector>

#include "renderer/animation/spin.h"
#include "renderer/math/degrees.h"
#include "tests/unit/animation/animation_test_support.h"

namespace versor {
namespace {

using animation_test::imathTrs;
using animation_test::Random;
using animation_test::toImath;
using animation_test::turn;

Imath::V3d toImath(const Vec3& v) { return {v.x, v.y, v.z}; }

AnimatedTransform turning(const Quaternion& from, const Quaternion& to, double f0, double f1) {
    AnimatedTransform transform;
    transform.rotation =
        RotationTrack({{f0, from, std::nullopt}, {f1, to, std::nullopt}}, RotationInterpolation::Slerp);
    return transform;
}

double stepTime(double open, double close, std::size_t i, std::size_t n) {
    return i + 1 == n ? close : open + i * ((close - open) / (n - 1));
}

// Every double of a and b is the same, bit for bit.
bool sameBits(const TrsTransform& a, const TrsTransform& b) {
    const std::array<double, 13> x{a.translation.x, a.translation.y, a.translation.z, a.rotation.x, a.rotation.y,
                                   a.rotation.z,    a.rotation.w,    a.scale.x,       a.scale.y,    a.scale.z,
                                   a.pivot.x,       a.pivot.y,       a.pivot.z};
    const std::array<double, 13> y{b.translation.x, b.translation.y, b.translation.z, b.rotation.x, b.rotation.y,
                                   b.rotation.z,    b.rotation.w,    b.scale.x,       b.scale.y,    b.scale.z,
                                   b.pivot.x,       b.pivot.y,       b.pivot.z};
    return std::memcmp(x.data(), y.data(), sizeof x) == 0;
}

// A node turning from `from` to `to` and moving from t0 to t1 over frames 0 to 10, scaled
// uniformly from s0 to s1 (a parent with a non-uniform scale could not hold a turning child).
std::shared_ptr<AnimatedTransform> node(const Quaternion& from, const Quaternion& to, const Vec3& t0, const Vec3& t1,
                                        double s0, double s1) {
    auto transform = std::make_shared<AnimatedTransform>(turning(from, to, 0, 10));
    transform->translation = VectorTrack({{0, t0}, {10, t1}}, VectorInterpolation::Linear);
    transform->scale = VectorTrack({{0, {s0, s0, s0}}, {10, {s1, s1, s1}}}, VectorInterpolation::Linear);
    return transform;
}

// The transform's own tracks at `frame`, as if it had no parent.
TrsTransform placedWithoutParent(const AnimatedTransform& transform, double frame) {
    AnimatedTransform alone = transform;
    alone.parent = nullptr;
    return alone.at(frame);
}

// The memoised evaluation of one frame (each parent once) gives at()'s bits for every node of a
// three-level hierarchy: the grandparent, the parent, children sharing it (one with a pivot,
// one dropping its scale as a camera does), whichever is asked first, before, between and
// after the keys.
TEST(AnimatedTransform, MemoisedParentsGiveTheBitsOfUnmemoisedEvaluation) {
    Random random(19);
    const auto grandparent = node(random.rotation(), random.rotation(), {1, 2, 3}, {-4, 0.5, 2}, 1, 2.5);
    auto parent = node(random.rotation(), random.rotation(), {0, 1, 0}, {3, -1, 0.25}, 0.5, 0.75);
    parent->parent = grandparent;
    std::vector<std::shared_ptr<AnimatedTransform>> children;
    for (int i = 0; i < 3; ++i) {
        auto child = node(random.rotation(), random.rotation(), random.vector(-2, 2), random.vector(-2, 2), 1, 1);
        child->scale =
            VectorTrack({{0, random.vector(0.5, 2)}, {10, random.vector(0.5, 2)}}, VectorInterpolation::Linear);
        child->parent = parent;
        children.push_back(child);
    }
    children[1]->pivot = {0.25, -0.5, 1};
    children[2]->dropsScale = true;
    for (const double frame : {-3.0, 0.0, 0.37, 2.5, 5.0, 7.125, 10.0, 13.0}) {
        TransformsAtFrame memoised(frame);
        for (const auto& child : children)
            EXPECT_TRUE(sameBits(memoised.at(*child), child->at(frame))) << "frame " << frame;
        // Asked after its children, the parent and grandparent come from the memo: still at()'s.
        EXPECT_TRUE(sameBits(memoised.at(*parent), parent->at(frame))) << "frame " << frame;
        EXPECT_TRUE(sameBits(memoised.at(*grandparent), grandparent->at(frame))) << "frame " << frame;
        // And the other way round, on a fresh frame's memo.
        TransformsAtFrame parentsFirst(frame);
        EXPECT_TRUE(sameBits(parentsFirst.at(*grandparent), grandparent->at(frame))) << "frame " << frame;
        EXPECT_TRUE(sameBits(parentsFirst.at(*parent), parent->at(frame))) << "frame " << frame;
        for (const auto& child : children)
            EXPECT_TRUE(sameBits(parentsFirst.at(*child), child->at(frame))) << "frame " << frame;
        // The composition is real: the children move with their ancestors.
        EXPECT_FALSE(sameBits(memoised.at(*children[0]), placedWithoutParent(*children[0], frame)));
    }
}

TEST(AnimatedTransform, SlerpTrackMatchesImathTrsMatrices) {
    Random random(51);
    for (int n = 0; n < 3000; ++n) {
        const Quaternion q0 = random.rotation(), q1 = random.rotation();
        const double f0 = random.uniform(-50, 50), f1 = f0 + random.uniform(0.5, 100);
        const Vec3 t0 = random.vector(-10, 10), t1 = random.vector(-10, 10);
        const Vec3 s0 = random.vector(0.2, 3), s1 = random.vector(0.2, 3);
        AnimatedTransform transform;
        transform.translation = VectorTrack({{f0, t0}, {f1, t1}}, VectorInterpolation::Linear);
        transform.rotation =
            RotationTrack({{f0, q0, std::nullopt}, {f1, q1, std::nullopt}}, RotationInterpolation::Slerp);
        transform.scale = VectorTrack({{f0, s0}, {f1, s1}}, VectorInterpolation::Linear);
        for (int k = 0; k < 6; ++k) {
            const double f = k == 0 ? f0 : k == 1 ? f1 : random.uniform(f0, f1);
            const double t = (f - f0) / (f1 - f0);
            const Mat4 expected =
                imathTrs((1 - t) * toImath(t0) + t * toImath(t1), Imath::slerpShortestArc(toImath(q0), toImath(q1), t),
                         (1 - t) * toImath(s0) + t * toImath(s1));
            const Mat4 actual = toMatrix(transform.at(f));
            for (int r = 0; r < 4; ++r)
                for (int c = 0; c < 4; ++c)
                    ASSERT_NEAR(actual.m[r][c], expected.m[r][c], 1e-9)
                        << "pair " << n << " frame " << f << " [" << r << "][" << c << "]";
        }
    }
}

TEST(AnimatedTransform, ConstantHasItsPartsAtEveryFrame) {
    const TrsTransform parts{{1, -2, 3}, normalize(Quaternion(0.1, 0.2, 0.3, 0.9)), {2, 2, 0.5}};
    const AnimatedTransform transform = AnimatedTransform::constant(parts);
    EXPECT_TRUE(transform.isConstant());
    for (double f : {-100.0, 0.0, 3.25, 1e6}) EXPECT_EQ(transform.at(f), parts);
    AnimatedTransform moving = transform;
    moving.translation = VectorTrack({{0, {0, 0, 0}}, {1, {1, 0, 0}}}, VectorInterpolation::Linear);
    EXPECT_FALSE(moving.isConstant());
}

TEST(MotionSteps, NinetyDegreeTurnTakesSevenStepsOf15Degrees) {
    Random random(52);
    const Quaternion q0 = random.rotation();
    const AnimatedTransform transform = turning(q0, turn(random.direction(), degreesToRadians(90)) * q0, 0, 1);
    const std::vector<TrsTransform> steps = motionSteps(transform, 0, 1);
    ASSERT_EQ(steps.size(), 7u);
    for (std::size_t i = 1; i < steps.size(); ++i)
        EXPECT_NEAR(angularDistance(steps[i - 1].rotation, steps[i].rotation), degreesToRadians(15), 1e-12);
    // 150 degrees over a shutter of two frames: 10 steps, 11 transforms.
    EXPECT_EQ(motionSteps(turning(q0, turn({0, 0, 1}, degreesToRadians(150)) * q0, 0, 2), 0, 2).size(), 11u);
}

TEST(MotionSteps, TurnsWithinTheShutterNeverStepMoreThan15Degrees) {
    Random random(53);
    for (int n = 0; n < 20; ++n) {
        const std::vector<RotationKey> keys{{0, random.rotation(), {}},
                                            {0.4, random.rotation(), {}},
                                            {1.1, random.rotation(), {}},
                                            {1.5, random.rotation(), {}}};
        AnimatedTransform transform;
        transform.rotation = RotationTrack(keys, n % 2 ? RotationInterpolation::Squad : RotationInterpolation::Slerp);
        const MotionSampling sampling = sampleMotion(transform, 0.2, 1.3);
        EXPECT_FALSE(sampling.capped);
        EXPECT_LE(sampling.maxStepDegrees, kMaxMotionStepDegrees * (1 + 1e-9));
        for (std::size_t i = 1; i < sampling.steps.size(); ++i)
            EXPECT_LE(angularDistance(sampling.steps[i - 1].rotation, sampling.steps[i].rotation),
                      degreesToRadians(kMaxMotionStepDegrees) * (1 + 1e-9));
        // Fewest: one step fewer would leave some step wider than 15 degrees, which sampling
        // the track at the steps' times shows (up to the fine sampling's resolution).
        const std::size_t count = sampling.steps.size();
        if (count > 2) {
            double widest = 0;
            const std::size_t fewer = count - 1;
            for (std::size_t i = 0; i + 1 < fewer; ++i) {
                double path = 0;
                for (int s = 0; s < 64; ++s) {
                    const double a = stepTime(0.2, 1.3, i, fewer), b = stepTime(0.2, 1.3, i + 1, fewer);
                    path += angularDistance(transform.rotation.at(a + (b - a) * s / 64),
                                            transform.rotation.at(a + (b - a) * (s + 1) / 64));
                }
                widest = std::max(widest, path);
            }
            EXPECT_GT(widest, degreesToRadians(kMaxMotionStepDegrees) * 0.99) << count << " steps";
        }
    }
}

TEST(MotionSteps, TurningAwayAndBackWithinOneStepIsNotStill) {
    // 170 degrees out and back inside the shutter: the ends are one rotation, but the path
    // is 340 degrees, which takes at least 340 / 15 = 22.7, so 23 steps, 24 transforms.
    const Vec3 y{0, 1, 0};
    AnimatedTransform transform;
    transform.rotation = RotationTrack({{0, Quaternion::identity(), {}},
                                        {0.5, quaternionFromAxisAngleDegrees(y, 170), {}},
                                        {1, Quaternion::identity(), {}}},
                                       RotationInterpolation::Slerp);
    const std::vector<TrsTransform> steps = motionSteps(transform, 0, 1);
    EXPECT_EQ(steps.front().rotation, steps.back().rotation);
    EXPECT_GE(steps.size(), 24u);
    for (std::size_t i = 1; i < steps.size(); ++i)
        EXPECT_LE(angularDistance(steps[i - 1].rotation, steps[i].rotation), degreesToRadians(15) * (1 + 1e-9));
}

TEST(MotionSteps, ExcursionInsideOneStepIsMeasuredAlongItsPath) {
    // 35 degrees out and back within [0.45, 0.55]: a 70-degree path, so at least 6 steps; but 6
    // uniform steps put the whole excursion inside the one from 0.4 to 0.6, whose ends are the
    // same rotation. Measured along the path, every step must be within 15 degrees.
    const Vec3 x{1, 0, 0};
    AnimatedTransform transform;
    transform.rotation = RotationTrack({{0, Quaternion::identity(), {}},
                                        {0.45, Quaternion::identity(), {}},
                                        {0.5, quaternionFromAxisAngleDegrees(x, 35), {}},
                                        {0.55, Quaternion::identity(), {}},
                                        {1, Quaternion::identity(), {}}},
                                       RotationInterpolation::Slerp);
    const std::vector<TrsTransform> steps = motionSteps(transform, 0, 1);
    ASSERT_GT(steps.size(), 6u);
    const std::size_t n = steps.size();
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const double a = stepTime(0, 1, i, n), b = stepTime(0, 1, i + 1, n);
        double path = 0;
        for (int s = 0; s < 64; ++s)
            path += angularDistance(transform.rotation.at(a + (b - a) * s / 64),
                                    transform.rotation.at(a + (b - a) * (s + 1) / 64));
        // The step choice samples the path (8 or more times per step), so it may miss a sliver
        // of a corner between two samples.
        EXPECT_LE(path, degreesToRadians(15) * 1.02) << "step " << i << " of " << n - 1;
    }
}

TEST(MotionSteps, ConstantTransformGivesTwoEqualSteps) {
    const AnimatedTransform still =
        AnimatedTransform::constant({{1, 2, 3}, normalize(Quaternion(1, 1, 0, 1)), {1, 1, 2}});
    const std::vector<TrsTransform> steps = motionSteps(still, 4.75, 5.25);
    ASSERT_EQ(steps.size(), 2u);
    EXPECT_EQ(steps[0], steps[1]);
    // Only translating: the rotation adds no steps, and the ends are the translation's.
    AnimatedTransform sliding = still;
    sliding.translation = VectorTrack({{0, {0, 0, 0}}, {8, {8, 0, 0}}}, VectorInterpolation::Linear);
    const std::vector<TrsTransform> slide = motionSteps(sliding, 4.75, 5.25);
    ASSERT_EQ(slide.size(), 2u);
    EXPECT_EQ(slide[0].translation, (Vec3{4.75, 0, 0}));
    EXPECT_EQ(slide[1].translation, (Vec3{5.25, 0, 0}));
}

TEST(MotionSteps, FastSpinIsCappedAt129Steps) {
    const Vec3 y{0, 1, 0};
    AnimatedTransform transform;
    // 400 degrees in one frame: 400 / 15 = 26.7, so 27 steps of 14.8 degrees, 28 transforms.
    transform.rotation =
        RotationTrack(spinKeys({y, 400, 0, 1, false}, Quaternion::identity()), RotationInterpolation::Slerp);
    const MotionSampling fast = sampleMotion(transform, 0, 1);
    EXPECT_EQ(fast.steps.size(), 28u);
    EXPECT_FALSE(fast.capped);
    EXPECT_NEAR(fast.maxStepDegrees, 400.0 / 27, 1e-9);
    // 5000 degrees would need 334 steps; the cap leaves 128 of 39.06 degrees, and says so.
    transform.rotation =
        RotationTrack(spinKeys({y, 5000, 0, 1, false}, Quaternion::identity()), RotationInterpolation::Slerp);
    const MotionSampling capped = sampleMotion(transform, 0, 1);
    ASSERT_EQ(capped.steps.size(), std::size_t(kMaxMotionSteps));
    EXPECT_TRUE(capped.capped);
    EXPECT_NEAR(capped.maxStepDegrees, 5000.0 / 128, 1e-9);
    for (std::size_t i = 1; i < capped.steps.size(); ++i)
        EXPECT_NEAR(angularDistance(capped.steps[i - 1].rotation, capped.steps[i].rotation),
                    degreesToRadians(5000.0 / 128), 1e-9);
    EXPECT_EQ(motionSteps(transform, 0, 1).size(), std::size_t(kMaxMotionSteps));
}

TEST(MotionSteps, StepIIsTheTransformAtItsUniformTime) {
    Random random(54);
    AnimatedTransform transform;
    transform.rotation =
        RotationTrack({{0, random.rotation(), {}}, {3, random.rotation(), {}}, {7, random.rotation(), {}}},
                      RotationInterpolation::Squad);
    transform.translation = VectorTrack(
        {{0, random.vector(-1, 1)}, {2, random.vector(-1, 1)}, {9, random.vector(-1, 1)}}, VectorInterpolation::Smooth);
    transform.scale = VectorTrack({{1, {1, 1, 1}}, {5, {2, 3, 4}}}, VectorInterpolation::Linear);
    const double open = 1.7, close = 4.3;
    const std::vector<TrsTransform> steps = motionSteps(transform, open, close);
    ASSERT_GE(steps.size(), 3u);
    const double dt = (close - open) / double(steps.size() - 1);
    for (std::size_t i = 0; i + 1 < steps.size(); ++i) EXPECT_EQ(steps[i], transform.at(open + i * dt)) << "step " << i;
    EXPECT_EQ(steps.back(), transform.at(close));
}

TEST(MotionSteps, RejectsAShutterThatDoesNotOpenBeforeItCloses) {
    const AnimatedTransform still = AnimatedTransform::constant({});
    EXPECT_THROW(motionSteps(still, 1, 1), std::invalid_argument);
    EXPECT_THROW(motionSteps(still, 2, 1), std::invalid_argument);
    EXPECT_THROW(motionSteps(still, NAN, 1), std::invalid_argument);
    EXPECT_THROW(motionSteps(still, 0, INFINITY), std::invalid_argument);
}

}  // namespace
}  // namespace versor
