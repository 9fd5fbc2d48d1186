// GreatArcMeter: slerp is on the great arc (0, bit for bit, on every path), step and nlerp are
// off it by the amounts their formulas give, an Euler blend of the gimbal-lock keys strays by
// what blending the angles turns, and frames outside the keys clamp to the end keys.
#include "renderer/animation/great_arc.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "renderer/core/error.h"
#include "renderer/math/degrees.h"
#include "tests/unit/animation/animation_test_support.h"

namespace versor {
namespace {

using animation_test::kPi;
using animation_test::Random;

const Vec3 kY{0, 1, 0};
const Vec3 kZ{0, 0, 1};

RotationTrack quarterTurnAboutZ(RotationInterpolation interpolation) {
    return RotationTrack(
        {{0, Quaternion::identity(), std::nullopt}, {4, quaternionFromAxisAngleDegrees(kZ, 90), std::nullopt}},
        interpolation);
}

TEST(GreatArc, SlerpIsOnTheGreatArcAtConstantSpeed) {
    Random random(71);
    for (const RotationPath path : {RotationPath::Shortest, RotationPath::Long}) {
        std::vector<RotationKey> keys;
        for (int i = 0; i < 6; ++i) keys.push_back({10.0 * i, random.rotation(), std::nullopt});
        const GreatArcMeter meter(RotationTrack(keys, RotationInterpolation::Slerp, path));
        for (double frame = 0.25; frame < 50; frame += 0.5) {
            const GreatArcPosition p = meter.at(frame);
            EXPECT_EQ(p.offRadians, 0.0) << frame;  // the track's slerp is the reference itself
            EXPECT_EQ(p.segment, static_cast<std::size_t>(frame / 10)) << frame;
            EXPECT_NEAR(p.fraction, std::fmod(frame, 10.0) / 10, 1e-15) << frame;
            const double along = p.fraction * p.arcRadians;
            // The angle from the first key folds back after a half turn on the long path.
            EXPECT_NEAR(p.turnedRadians, along <= kPi ? along : 2 * kPi - along, 1e-12) << frame;
            if (path == RotationPath::Long) {
                EXPECT_GE(p.arcRadians, kPi);
            }
        }
    }
}

TEST(GreatArc, StepLagsBehindTheArcByEverythingSlerpHasTurned) {
    const GreatArcMeter meter(quarterTurnAboutZ(RotationInterpolation::Step));
    const GreatArcPosition p = meter.at(1);
    EXPECT_EQ(p.fraction, 0.25);
    EXPECT_NEAR(p.arcRadians, kPi / 2, 1e-15);
    EXPECT_EQ(p.turnedRadians, 0.0);
    EXPECT_NEAR(p.offRadians, kPi / 8, 1e-15);  // slerp is 22.5 degrees round by then
}

TEST(GreatArc, NlerpKeepsToTheArcButNotToItsSpeed) {
    // At a quarter of the way, nlerp's quaternion is 0.75 q0 + 0.25 q1 normalized: a turn about
    // z by 2 atan2(0.25 sin 45, 0.75 + 0.25 cos 45) = 21.60 degrees, behind slerp's 22.5.
    const GreatArcMeter meter(quarterTurnAboutZ(RotationInterpolation::Nlerp));
    const double s = std::sqrt(0.5);
    const double nlerpTurn = 2 * std::atan2(0.25 * s, 0.75 + 0.25 * s);
    const GreatArcPosition p = meter.at(1);
    EXPECT_NEAR(p.turnedRadians, nlerpTurn, 1e-15);
    EXPECT_NEAR(p.offRadians, kPi / 8 - nlerpTurn, 1e-15);
    EXPECT_NEAR(radiansToDegrees(p.offRadians), 0.90, 0.01);
    // Both keys are about z, so an Euler blend turns only z at constant speed: slerp exactly.
    EXPECT_NEAR(p.eulerBlendOffRadians, 0.0, 1e-15);
}

// scenes/gimbal-lock.json: (0, 0, 0) to (90, 90, 90) degrees, extrinsic XYZ, which ends locked
// and is a 90 degree turn about y. The blended angles (45, 45, 45) half way are 33.68 degrees
// from slerp's 45 about y, where slerp itself is exactly on the arc. (The scene's frames 1-48
// miss the midpoint: there inspect measures 33.67 at most.)
TEST(GreatArc, EulerBlendOfTheGimbalLockKeysStraysFromTheArc) {
    const EulerSequence xyz{EulerOrder::XYZ, EulerConvention::Extrinsic};
    const EulerAngles end{kPi / 2, kPi / 2, kPi / 2};
    const std::vector<RotationKey> keys{{1, Quaternion::identity(), EulerAngles{}},
                                        {49, quaternionFromEulerDegrees({90, 90, 90}, xyz.order, xyz.convention), end}};
    const GreatArcPosition slerped =
        GreatArcMeter(RotationTrack(keys, RotationInterpolation::Slerp, RotationPath::Shortest, xyz)).at(25);
    const GreatArcPosition blended =
        GreatArcMeter(RotationTrack(keys, RotationInterpolation::Euler, RotationPath::Shortest, xyz)).at(25);
    const double expected = angularDistance(quaternionFromEulerDegrees({45, 45, 45}, xyz.order, xyz.convention),
                                            quaternionFromAxisAngleDegrees(kY, 45));
    EXPECT_NEAR(slerped.arcRadians, kPi / 2, 1e-15);
    EXPECT_EQ(slerped.offRadians, 0.0);
    EXPECT_NEAR(slerped.eulerBlendOffRadians, expected, 1e-14);
    EXPECT_NEAR(radiansToDegrees(expected), 33.684, 0.001);
    // The Euler track is its own Euler blend, and it rushes ahead: 64.74 degrees turned at half way.
    EXPECT_NEAR(blended.offRadians, expected, 1e-14);
    EXPECT_EQ(blended.eulerBlendOffRadians, blended.offRadians);
    EXPECT_NEAR(radiansToDegrees(blended.turnedRadians), 64.737, 0.001);
}

TEST(GreatArc, FramesOutsideTheKeysHoldTheEndKeys) {
    const GreatArcMeter meter(quarterTurnAboutZ(RotationInterpolation::Slerp));
    const GreatArcPosition before = meter.at(-3);
    EXPECT_EQ(before.segment, 0u);
    EXPECT_EQ(before.fraction, 0.0);
    EXPECT_EQ(before.turnedRadians, 0.0);
    const GreatArcPosition after = meter.at(9);
    EXPECT_EQ(after.fraction, 1.0);
    EXPECT_NEAR(after.turnedRadians, kPi / 2, 1e-15);
    EXPECT_NEAR(after.offRadians, 0.0, 1e-15);
}

TEST(GreatArc, NeedsTwoKeysAndAFiniteFrame) {
    EXPECT_THROW(GreatArcMeter(RotationTrack(Quaternion::identity())), std::invalid_argument);
    const GreatArcMeter meter(quarterTurnAboutZ(RotationInterpolation::Slerp));
    EXPECT_THROW(meter.at(std::nan("")), MathError);
}

}  // namespace
}  // namespace versor
