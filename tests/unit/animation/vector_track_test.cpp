// VectorTrack: each interpolation's values, the keys met exactly, clamping, tangent continuity
// of Smooth, binary search over many keys, and rejected keys.
#include "renderer/animation/vector_track.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "renderer/core/error.h"
#include "tests/unit/animation/animation_test_support.h"

namespace versor {
namespace {

using animation_test::Random;

void expectNear(const Vec3& a, const Vec3& b, double tolerance) {
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
    EXPECT_NEAR(a.z, b.z, tolerance);
}

// Keys at irregular frames with random values.
std::vector<VectorKey> randomKeys(Random& random, int count) {
    std::vector<VectorKey> keys;
    double frame = random.uniform(-20, 20);
    for (int i = 0; i < count; ++i) {
        keys.push_back({frame, random.vector(-5, 5)});
        frame += random.uniform(0.25, 12);
    }
    return keys;
}

TEST(VectorTrack, LinearIsExactAtTheMidpoint) {
    const VectorTrack track({{0, {1, 2, 3}}, {10, {3, -2, 7}}}, VectorInterpolation::Linear);
    EXPECT_EQ(track.at(5), (Vec3{2, 0, 5}));
    EXPECT_EQ(track.at(2.5), (Vec3{1.5, 1, 4}));
    EXPECT_EQ(track.at(0), (Vec3{1, 2, 3}));
    EXPECT_EQ(track.at(10), (Vec3{3, -2, 7}));
}

TEST(VectorTrack, LinearHoldBetweenEqualKeysIsBitIdentical) {
    const Vec3 held{0.1, -0.7, 1e-3};
    const VectorTrack track({{0, {5, 5, 5}}, {1, held}, {4, held}, {9, {0, 0, 0}}}, VectorInterpolation::Linear);
    for (double f = 1; f <= 4; f += 0.0625) EXPECT_EQ(track.at(f), held) << "frame " << f;
}

TEST(VectorTrack, StepHoldsEachKeyUntilTheNext) {
    const VectorTrack track({{0, {1, 0, 0}}, {10, {2, 0, 0}}, {20, {3, 0, 0}}}, VectorInterpolation::Step);
    EXPECT_EQ(track.at(0), (Vec3{1, 0, 0}));
    EXPECT_EQ(track.at(9.999), (Vec3{1, 0, 0}));
    EXPECT_EQ(track.at(std::nextafter(10.0, 0.0)), (Vec3{1, 0, 0}));
    EXPECT_EQ(track.at(10), (Vec3{2, 0, 0}));
    EXPECT_EQ(track.at(19.5), (Vec3{2, 0, 0}));
    EXPECT_EQ(track.at(20), (Vec3{3, 0, 0}));
}

TEST(VectorTrack, SmoothPassesThroughEveryKeyExactly) {
    Random random(11);
    const std::vector<VectorKey> keys = randomKeys(random, 9);
    const VectorTrack track(keys, VectorInterpolation::Smooth);
    for (const VectorKey& key : keys) EXPECT_EQ(track.at(key.frame), key.value) << "frame " << key.frame;
}

TEST(VectorTrack, SmoothMidpointIsTheHermiteFormulaWithTangentsPerFrame) {
    // Keys at frames 0, 2, 6, 7: the tangents are (p2 - p0) / 6 at key 1 and (p3 - p1) / 5 at
    // key 2 (value per frame); over the 4-frame segment between them the Hermite midpoint is
    // (p1 + p2) / 2 + 4 (m1 - m2) / 8.
    const Vec3 p0{0, 0, 0}, p1{1, 4, -2}, p2{3, 1, 5}, p3{2, 2, 2};
    const VectorTrack track({{0, p0}, {2, p1}, {6, p2}, {7, p3}}, VectorInterpolation::Smooth);
    const Vec3 m1 = (p2 - p0) / 6.0, m2 = (p3 - p1) / 5.0;
    expectNear(track.at(4), 0.5 * (p1 + p2) + 0.5 * (m1 - m2), 1e-14);
    // The end tangents are one-sided: over the first segment, m0 = (p1 - p0) / 2.
    const Vec3 m0 = (p1 - p0) / 2.0;
    expectNear(track.at(1), 0.5 * (p0 + p1) + 0.25 * (m0 - m1), 1e-14);
}

TEST(VectorTrack, SmoothWithTwoKeysIsLinear) {
    const VectorTrack smooth({{3, {1, -1, 2}}, {11, {5, 7, -6}}}, VectorInterpolation::Smooth);
    const VectorTrack linear({{3, {1, -1, 2}}, {11, {5, 7, -6}}}, VectorInterpolation::Linear);
    for (double f = 3; f <= 11; f += 0.25) expectNear(smooth.at(f), linear.at(f), 1e-14);
}

TEST(VectorTrack, SmoothHasContinuousFirstDerivativeAtInnerKeys) {
    Random random(12);
    const std::vector<VectorKey> keys = randomKeys(random, 12);
    const VectorTrack smooth(keys, VectorInterpolation::Smooth);
    const VectorTrack linear(keys, VectorInterpolation::Linear);
    const double h = 1e-5;
    for (std::size_t i = 1; i + 1 < keys.size(); ++i) {
        const double f = keys[i].frame;
        const Vec3 left = (smooth.at(f) - smooth.at(f - h)) / h;
        const Vec3 right = (smooth.at(f + h) - smooth.at(f)) / h;
        const Vec3 tangent = (keys[i + 1].value - keys[i - 1].value) / (keys[i + 1].frame - keys[i - 1].frame);
        // One-sided differences are off by h/2 times the second derivative (a few units here).
        expectNear(left, tangent, 1e-3);
        expectNear(right, tangent, 1e-3);
        // The same check sees the kink a linear track has at the key.
        const Vec3 kink = (linear.at(f + h) - linear.at(f)) / h - (linear.at(f) - linear.at(f - h)) / h;
        EXPECT_GT(length(kink), 1e-2) << "key " << i;
    }
}

TEST(VectorTrack, ClampsBeforeTheFirstAndAfterTheLastKey) {
    Random random(13);
    const std::vector<VectorKey> keys = randomKeys(random, 5);
    for (VectorInterpolation interpolation :
         {VectorInterpolation::Linear, VectorInterpolation::Step, VectorInterpolation::Smooth}) {
        const VectorTrack track(keys, interpolation);
        EXPECT_EQ(track.at(keys.front().frame - 1), keys.front().value);
        EXPECT_EQ(track.at(-1e300), keys.front().value);
        EXPECT_EQ(track.at(keys.back().frame + 0.5), keys.back().value);
        EXPECT_EQ(track.at(1e300), keys.back().value);
    }
}

TEST(VectorTrack, FindsTheSegmentAmongThousandsOfKeys) {
    Random random(14);
    const std::vector<VectorKey> keys = randomKeys(random, 5000);
    const VectorTrack track(keys, VectorInterpolation::Linear);
    for (int n = 0; n < 2000; ++n) {
        const double f = random.uniform(keys.front().frame, keys.back().frame);
        std::size_t i = 0;
        while (keys[i + 1].frame <= f) ++i;
        const double u = (f - keys[i].frame) / (keys[i + 1].frame - keys[i].frame);
        const Vec3 expected{std::lerp(keys[i].value.x, keys[i + 1].value.x, u),
                            std::lerp(keys[i].value.y, keys[i + 1].value.y, u),
                            std::lerp(keys[i].value.z, keys[i + 1].value.z, u)};
        ASSERT_EQ(track.at(f), expected) << "frame " << f << ", segment " << i;
    }
}

TEST(VectorTrack, IsConstantOnlyWhenEveryKeyIsEqual) {
    EXPECT_TRUE(VectorTrack(Vec3{1, 2, 3}).isConstant());
    EXPECT_TRUE(
        VectorTrack({{0, {1, 2, 3}}, {5, {1, 2, 3}}, {9, {1, 2, 3}}}, VectorInterpolation::Smooth).isConstant());
    EXPECT_FALSE(VectorTrack({{0, {1, 2, 3}}, {5, {1, 2, 3}}, {9, {1, 2, 4}}}, VectorInterpolation::Step).isConstant());
    EXPECT_EQ(VectorTrack(Vec3{1, 2, 3}).at(-7.5), (Vec3{1, 2, 3}));
}

TEST(VectorTrack, CubicSplineMeetsItsKeysAndLeavesThemAlongItsTangents) {
    const VectorTrack track({{0, {0, 0, 0}}, {10, {1, 2, 3}}}, {{{9, 9, 9}, {0.5, 0, 0}}, {{0, 0.25, 0}, {9, 9, 9}}});
    EXPECT_EQ(track.at(0), (Vec3{0, 0, 0}));
    EXPECT_EQ(track.at(10), (Vec3{1, 2, 3}));
    // The slope at each end is that key's tangent on the segment's side (per frame).
    const double h = 1e-6;
    EXPECT_NEAR((track.at(h).x - track.at(0).x) / h, 0.5, 1e-5);
    EXPECT_NEAR((track.at(10).y - track.at(10 - h).y) / h, 0.25, 1e-5);
    EXPECT_FALSE(track.isConstant());
    // Equal keys with tangents move; without, they hold.
    EXPECT_FALSE(VectorTrack({{0, {1, 1, 1}}, {4, {1, 1, 1}}}, {{{0, 0, 0}, {1, 0, 0}}, {}}).isConstant());
    EXPECT_TRUE(VectorTrack({{0, {1, 1, 1}}, {4, {1, 1, 1}}}, {{}, {}}).isConstant());
    EXPECT_THROW(VectorTrack({{0, {0, 0, 0}}}, std::vector<VectorTangents>{}), std::invalid_argument);
    EXPECT_THROW(VectorTrack({{0, {0, 0, 0}}}, {{{NAN, 0, 0}, {0, 0, 0}}}), std::invalid_argument);
}

TEST(VectorTrack, RejectsKeysThatBreakTheContract) {
    const auto make = [](std::vector<VectorKey> keys) {
        return VectorTrack(std::move(keys), VectorInterpolation::Linear);
    };
    EXPECT_THROW(make({}), std::invalid_argument);
    EXPECT_THROW(make({{1, {0, 0, 0}}, {1, {1, 0, 0}}}), std::invalid_argument);
    EXPECT_THROW(make({{2, {0, 0, 0}}, {1, {1, 0, 0}}}), std::invalid_argument);
    EXPECT_THROW(make({{NAN, {0, 0, 0}}}), std::invalid_argument);
    EXPECT_THROW(make({{0, {0, INFINITY, 0}}}), std::invalid_argument);
    EXPECT_THROW(VectorTrack({{0, {0, 0, 0}}}, static_cast<VectorInterpolation>(7)), std::invalid_argument);
    EXPECT_THROW(VectorTrack(Vec3{1, 1, 1}).at(NAN), MathError);
}

}  // namespace
}  // namespace versor
