// spinKeys: full turns return to the start, even speed for any number of turns, key spacing,
// the loop rule, composition after the base rotation, and rejected spins.
#include "renderer/animation/spin.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "renderer/math/degrees.h"
#include "renderer/math/trs_transform.h"
#include "tests/unit/animation/animation_test_support.h"

namespace versor {
namespace {

using animation_test::kPi;
using animation_test::Random;
using animation_test::turn;

RotationTrack spinTrack(const Spin& spin, const Quaternion& base) {
    return RotationTrack(spinKeys(spin, base), RotationInterpolation::Slerp);
}

double maxDifference(const Mat4& a, const Mat4& b) {
    double d = 0;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(a.m[r][c] - b.m[r][c]));
    return d;
}

TEST(Spin, FullTurnReturnsToTheStartMatrix) {
    Random random(41);
    for (int n = 0; n < 50; ++n) {
        const Quaternion base = random.rotation();
        const Vec3 axis = n % 2 ? random.direction() : Vec3{0, 1, 0};
        const RotationTrack loop = spinTrack({axis, 360, 1, 48, true}, base);
        const RotationTrack once = spinTrack({axis, 360, 1, 48, false}, base);
        const Mat4 start = toMat4(base);
        EXPECT_LT(maxDifference(toMat4(loop.at(1)), start), 1e-12);
        EXPECT_LT(maxDifference(toMat4(loop.at(49)), start), 1e-12);  // endFrame + 1
        EXPECT_GT(maxDifference(toMat4(loop.at(48)), start), 1e-2);   // one step short
        EXPECT_LT(maxDifference(toMat4(once.at(48)), start), 1e-12);  // endFrame
    }
}

TEST(Spin, TurnsByTheSameAngleEveryFrame) {
    Random random(42);
    for (double turns : {1.0, 2.5, -3.0, 10.0}) {
        const Quaternion base = random.rotation();
        const Vec3 axis = random.direction();
        const Spin spin{axis, 360 * turns, 0, 99, true};
        const RotationTrack track = spinTrack(spin, base);
        const double perFrame = degreesToRadians(360 * turns / 100);
        // Every step is the same turn about the axis; measured as an angle it is perFrame
        // folded into [0, pi].
        const Quaternion step = turn(axis, perFrame);
        const double folded = std::abs(std::remainder(perFrame, 2 * kPi));
        for (int f = 0; f < 100; ++f) {
            const Quaternion a = track.at(f), b = track.at(f + 1);
            ASSERT_NEAR(angularDistance(a, b), folded, 1e-12) << turns << " turns, frame " << f;
            ASSERT_NEAR(angularDistance(step * a, b), 0, 1e-12) << turns << " turns, frame " << f;
        }
    }
}

TEST(Spin, KeysAreEvenlySpacedAndAtMost120DegreesApart) {
    for (double degrees : {90.0, 120.0, 121.0, 360.0, 900.0, -1080.0, 3600.0}) {
        const std::vector<RotationKey> keys = spinKeys({{1, 0, 0}, degrees, 10, 33, true}, Quaternion::identity());
        const std::size_t n = static_cast<std::size_t>(std::max(1.0, std::ceil(std::abs(degrees) / 120)));
        ASSERT_EQ(keys.size(), n + 1) << degrees;
        EXPECT_EQ(keys.front().frame, 10);
        EXPECT_EQ(keys.back().frame, 34);
        for (std::size_t k = 1; k < keys.size(); ++k) {
            EXPECT_NEAR(keys[k].frame - keys[k - 1].frame, 24.0 / n, 1e-12);
            const double apart = angularDistance(keys[k - 1].rotation, keys[k].rotation);
            EXPECT_LE(apart, degreesToRadians(kMaxSpinKeyDegrees) + 1e-15);
            EXPECT_NEAR(apart, degreesToRadians(std::abs(degrees) / n), 1e-13);
        }
    }
}

TEST(Spin, WholeTurnsEndOnTheBaseExactly) {
    Random random(43);
    const Quaternion base = random.rotation();
    // Half the angle of n full turns is a multiple of 180 degrees, where the axis turn is
    // exactly +-1, so the last key is exactly +-base.
    EXPECT_EQ(spinKeys({{0, 1, 0}, 360, 0, 9, true}, base).back().rotation, -base);
    EXPECT_EQ(spinKeys({{0, 1, 0}, 720, 0, 9, true}, base).back().rotation, base);
    EXPECT_EQ(spinKeys({{0, 0, 3}, -1080, 0, 9, false}, base).back().rotation, -base);
    EXPECT_EQ(spinKeys({{0, 1, 0}, 360, 0, 9, true}, base).front().rotation, base);
    // A quarter turn is as exact as a double allows: sin 45 = cos 45 = sqrt(1/2), rounded once.
    const Quaternion quarter = spinKeys({{0, 1, 0}, 90, 0, 9, true}, Quaternion::identity()).back().rotation;
    EXPECT_EQ(quarter, Quaternion(0, std::sqrt(0.5), 0, std::sqrt(0.5)));
}

TEST(Spin, WithoutLoopCompletesOnTheEndFrame) {
    const Vec3 y{0, 1, 0};
    const RotationTrack once = spinTrack({y, 90, 0, 10, false}, Quaternion::identity());
    EXPECT_NEAR(angularDistance(once.at(5), turn(y, kPi / 4)), 0, 1e-15);
    EXPECT_NEAR(angularDistance(once.at(10), turn(y, kPi / 2)), 0, 1e-15);
    EXPECT_EQ(once.at(10), once.at(11));
    // With loop the same spin is one frame longer: at frame 10 it is 10/11 of the way.
    const RotationTrack loop = spinTrack({y, 90, 0, 10, true}, Quaternion::identity());
    EXPECT_NEAR(angularDistance(loop.at(10), turn(y, kPi / 2 * 10 / 11)), 0, 1e-15);
}

TEST(Spin, TurnsAboutTheWorldAxisAfterTheBaseRotation) {
    Random random(44);
    for (int n = 0; n < 50; ++n) {
        const Quaternion base = random.rotation();
        const Vec3 axis = random.direction();
        const RotationTrack track = spinTrack({axis, 250, 0, 19, true}, base);
        const double angle = degreesToRadians(250.0 * 7 / 20);
        EXPECT_NEAR(angularDistance(track.at(7), turn(axis, angle) * base), 0, 1e-12);
        EXPECT_GT(angularDistance(track.at(7), base * turn(axis, angle)), 1e-3);
    }
}

TEST(Spin, RejectsSpinsThatBreakTheContract) {
    const Quaternion q = Quaternion::identity();
    EXPECT_THROW(spinKeys({{0, 0, 0}, 360, 0, 10, true}, q), std::invalid_argument);
    EXPECT_THROW(spinKeys({{NAN, 0, 1}, 360, 0, 10, true}, q), std::invalid_argument);
    EXPECT_THROW(spinKeys({{0, 1, 0}, INFINITY, 0, 10, true}, q), std::invalid_argument);
    EXPECT_THROW(spinKeys({{0, 1, 0}, 360, 5, 4, true}, q), std::invalid_argument);
    EXPECT_THROW(spinKeys({{0, 1, 0}, 360, 5, 5, false}, q), std::invalid_argument);
    EXPECT_THROW(spinKeys({{0, 1, 0}, 360, 0, NAN, true}, q), std::invalid_argument);
    EXPECT_THROW(spinKeys({{0, 1, 0}, 360, 0, 10, true}, Quaternion(0, 0, 0, 2)), std::invalid_argument);
    EXPECT_THROW(spinKeys({{0, 1, 0}, 1e9, 0, 10, true}, q), std::invalid_argument);
    // One frame with loop is a valid (instant) turntable: the turn ends a frame later.
    EXPECT_EQ(spinKeys({{0, 1, 0}, 360, 5, 5, true}, q).back().frame, 6);
    // A tiny but non-zero axis is a direction like any other.
    EXPECT_NO_THROW(spinKeys({{0, 1e-200, 0}, 360, 0, 10, true}, q));
}

}  // namespace
}  // namespace versor
