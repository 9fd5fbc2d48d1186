// RotationTrack: slerp's constant speed against nlerp's computed unevenness, sign chaining and
// the long path, the half-turn boundary, clamping and exact keys, squad's smoothness and its
// two-key curve, step holds, Euler blending with gimbal lock and full turns, and bad keys.
#include "renderer/animation/rotation_track.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "renderer/core/error.h"
#include "renderer/math/degrees.h"
#include "tests/unit/animation/animation_test_support.h"

namespace versor {
namespace {

using animation_test::kPi;
using animation_test::Random;
using animation_test::relativeRotationVector;
using animation_test::toImath;
using animation_test::turn;

constexpr RotationInterpolation kAllInterpolations[] = {RotationInterpolation::Slerp, RotationInterpolation::Nlerp,
                                                        RotationInterpolation::Squad, RotationInterpolation::Step,
                                                        RotationInterpolation::Euler};

RotationTrack twoKeys(const Quaternion& q0, const Quaternion& q1, RotationInterpolation interpolation,
                      RotationPath path = RotationPath::Shortest, double f0 = 0, double f1 = 100) {
    return RotationTrack({{f0, q0, std::nullopt}, {f1, q1, std::nullopt}}, interpolation, path);
}

std::vector<RotationKey> randomKeys(Random& random, int count, double spacing = 0) {
    std::vector<RotationKey> keys;
    double frame = random.uniform(-10, 10);
    for (int i = 0; i < count; ++i) {
        keys.push_back({frame, random.rotation(), std::nullopt});
        frame += spacing > 0 ? spacing : random.uniform(0.5, 15);
    }
    return keys;
}

// The turn between consecutive integer frames first..last.
std::vector<double> frameSteps(const RotationTrack& track, int first, int last) {
    std::vector<double> steps;
    for (int f = first; f < last; ++f) steps.push_back(angularDistance(track.at(f), track.at(f + 1)));
    return steps;
}

TEST(RotationTrack, CubicSplineMeetsItsKeysKeepsTheirSignsAndStaysUnit) {
    const Quaternion a = Quaternion::identity();
    const Quaternion b = -quaternionFromAxisAngleDegrees({0, 1, 0}, 90);  // not chained onto a
    const RotationTrack track({{0, a, std::nullopt}, {8, b, std::nullopt}},
                              {{{}, {0, 0.05, 0, 0}}, {{0, -0.02, 0, 0.01}, {}}});
    EXPECT_EQ(track.at(0), a);
    EXPECT_EQ(track.at(8), b);
    EXPECT_EQ(toString(track.interpolation()), "cubicspline");
    for (double f = 0; f <= 8; f += 0.125) EXPECT_NEAR(length(track.at(f)), 1.0, 1e-15) << f;
    // Where the blend passes through zero the segment's first key stands in, never a NaN.
    const RotationTrack cancelling({{0, a, std::nullopt}, {2, -a, std::nullopt}}, {{}, {}});
    EXPECT_EQ(cancelling.at(1), a);
    EXPECT_THROW(RotationTrack({{0, a, std::nullopt}}, std::vector<QuaternionTangents>{}), std::invalid_argument);
}

TEST(RotationTrack, SlerpTurnsAtConstantAngularSpeed) {
    Random random(22);
    for (int n = 0; n < 300; ++n) {
        const Quaternion q0 = random.rotation();
        // Every fifth pair is 150 degrees apart, the nlerp case below; the rest are random.
        const Quaternion q1 = n % 5 == 0 ? turn(random.direction(), degreesToRadians(150)) * q0 : random.rotation();
        const RotationTrack track = twoKeys(q0, q1, RotationInterpolation::Slerp);
        const double theta = angularDistance(q0, q1);
        for (double step : frameSteps(track, 0, 100)) ASSERT_NEAR(step, theta / 100, 1e-9) << "pair " << n;
    }
}

TEST(RotationTrack, NlerpSpeedVariesAsItsFormulaSays) {
    // Keys theta = 150 degrees apart as rotations are Omega = theta / 2 apart on the unit
    // 3-sphere. nlerp at t points at phi(t) = atan2(t sin Omega, 1 - t + t cos Omega) from q0,
    // so the rotation has turned 2 phi(t); its speed runs from 2 sin Omega at the keys to
    // 4 sin Omega / (1 + cos Omega) mid-way, a ratio of 1 / cos^2(Omega / 2).
    const double theta = degreesToRadians(150), omega = theta / 2;
    const auto phi = [&](double t) { return std::atan2(t * std::sin(omega), 1 - t + t * std::cos(omega)); };
    std::vector<double> expected;
    for (int f = 0; f < 100; ++f) expected.push_back(2 * (phi((f + 1) / 100.0) - phi(f / 100.0)));
    const double expectedRatio =
        *std::max_element(expected.begin(), expected.end()) / *std::min_element(expected.begin(), expected.end());
    const double continuousRatio = 1 / (std::cos(omega / 2) * std::cos(omega / 2));
    ASSERT_GT(expectedRatio, 1.57);  // 1.5769 for steps of 1/100, 1.5888 in the limit
    ASSERT_LT(expectedRatio, continuousRatio);

    Random random(23);
    for (int n = 0; n < 50; ++n) {
        const Quaternion q0 = random.rotation();
        const Quaternion q1 = turn(random.direction(), theta) * q0;
        const std::vector<double> nlerpSteps = frameSteps(twoKeys(q0, q1, RotationInterpolation::Nlerp), 0, 100);
        for (std::size_t f = 0; f < nlerpSteps.size(); ++f) ASSERT_NEAR(nlerpSteps[f], expected[f], 1e-9);
        const double ratio = *std::max_element(nlerpSteps.begin(), nlerpSteps.end()) /
                             *std::min_element(nlerpSteps.begin(), nlerpSteps.end());
        EXPECT_NEAR(ratio, expectedRatio, 1e-7);
        const std::vector<double> slerpSteps = frameSteps(twoKeys(q0, q1, RotationInterpolation::Slerp), 0, 100);
        EXPECT_NEAR(*std::max_element(slerpSteps.begin(), slerpSteps.end()) /
                        *std::min_element(slerpSteps.begin(), slerpSteps.end()),
                    1.0, 1e-9);
    }
}

TEST(RotationTrack, NegatedKeysGiveTheSameMotion) {
    Random random(24);
    for (int n = 0; n < 100; ++n) {
        const std::vector<RotationKey> keys = randomKeys(random, 4);
        std::vector<RotationKey> negated = keys;
        for (std::size_t i = 1; i < negated.size(); i += 2) negated[i].rotation = -negated[i].rotation;
        for (RotationInterpolation interpolation : kAllInterpolations) {
            const RotationTrack a(keys, interpolation), b(negated, interpolation);
            for (double f = keys.front().frame - 1; f <= keys.back().frame + 1; f += 0.37)
                ASSERT_EQ(a.at(f), b.at(f)) << "frame " << f;
        }
        // The short way: mid-way between keys 0 and 1, slerp has turned half the angle.
        const RotationTrack slerp(negated, RotationInterpolation::Slerp);
        const double mid = 0.5 * (keys[0].frame + keys[1].frame);
        EXPECT_NEAR(angularDistance(keys[0].rotation, slerp.at(mid)),
                    0.5 * angularDistance(keys[0].rotation, keys[1].rotation), 1e-12);
    }
}

TEST(RotationTrack, LongPathGoesTheOtherWayRound) {
    Random random(25);
    for (int n = 0; n < 100; ++n) {
        const Quaternion q0 = random.rotation();
        const Vec3 axis = random.direction();
        const double theta = random.uniform(0.1, 3.0);
        const Quaternion q1 = turn(axis, theta) * q0;
        const Quaternion shortMid = twoKeys(q0, q1, RotationInterpolation::Slerp).at(50);
        const RotationTrack longTrack = twoKeys(q0, q1, RotationInterpolation::Slerp, RotationPath::Long);
        const Quaternion longMid = longTrack.at(50);
        EXPECT_NEAR(angularDistance(q0, shortMid), theta / 2, 1e-12);
        // The long way turns 2 pi - theta backwards about the same axis, half of it by mid-way.
        EXPECT_NEAR(angularDistance(q0, longMid), kPi - theta / 2, 1e-12);
        EXPECT_NEAR(angularDistance(longMid, turn(axis, -(kPi - theta / 2)) * q0), 0, 1e-7);
        EXPECT_NEAR(angularDistance(shortMid, longMid), kPi, 1e-7);
        // Long slerp picks the far arc from the keys' signs itself, so a negated key changes nothing.
        const RotationTrack negated = twoKeys(q0, -q1, RotationInterpolation::Slerp, RotationPath::Long);
        for (double f = 1; f < 100; f += 7) ASSERT_EQ(negated.at(f), longTrack.at(f));
        EXPECT_FALSE(longTrack.isConstant());
    }
}

TEST(RotationTrack, KeysJustUnderAndJustOverAHalfTurnApartTurnOppositeWays) {
    const Vec3 z{0, 0, 1}, x{1, 0, 0};
    const RotationTrack under = twoKeys(Quaternion::identity(), quaternionFromAxisAngleDegrees(z, 179),
                                        RotationInterpolation::Slerp, RotationPath::Shortest, 0, 10);
    const RotationTrack over = twoKeys(Quaternion::identity(), quaternionFromAxisAngleDegrees(z, 181),
                                       RotationInterpolation::Slerp, RotationPath::Shortest, 0, 10);
    // 179 degrees counter-clockwise: mid-way x has turned 89.5 degrees towards +y.
    const Vec3 xUnder = rotate(under.at(5), x), xOver = rotate(over.at(5), x);
    const double half = degreesToRadians(89.5);
    EXPECT_NEAR(xUnder.x, std::cos(half), 1e-12);
    EXPECT_NEAR(xUnder.y, std::sin(half), 1e-12);
    // 181 degrees is 179 clockwise: x turns towards -y.
    EXPECT_NEAR(xOver.x, std::cos(half), 1e-12);
    EXPECT_NEAR(xOver.y, -std::sin(half), 1e-12);
    EXPECT_NEAR(angularDistance(under.at(5), over.at(5)), 2 * half, 1e-12);
    // The second key was flipped onto the first's hemisphere: now a -179 degree turn.
    EXPECT_GT(over.keys()[1].rotation.w, 0);
    EXPECT_LT(over.keys()[1].rotation.z, 0);
}

TEST(RotationTrack, ClampsToTheEndKeysExactly) {
    Random random(26);
    const std::vector<RotationKey> keys = randomKeys(random, 5);
    for (RotationInterpolation interpolation : kAllInterpolations) {
        const RotationTrack track(keys, interpolation);
        const Quaternion first = track.at(keys.front().frame), last = track.at(keys.back().frame);
        EXPECT_EQ(track.at(keys.front().frame - 0.5), first);
        EXPECT_EQ(track.at(-1e300), first);
        EXPECT_EQ(track.at(keys.back().frame + 0.5), last);
        EXPECT_EQ(track.at(1e300), last);
        if (interpolation == RotationInterpolation::Euler) continue;  // its own composition, below
        EXPECT_EQ(first, track.keys().front().rotation);
        EXPECT_EQ(last, track.keys().back().rotation);
    }
}

TEST(RotationTrack, ReturnsEachKeyExactlyAtItsFrame) {
    Random random(27);
    const std::vector<RotationKey> keys = randomKeys(random, 7);
    for (RotationInterpolation interpolation : kAllInterpolations) {
        const RotationTrack track(keys, interpolation);
        for (std::size_t i = 0; i < keys.size(); ++i) {
            const Quaternion chained = track.keys()[i].rotation;
            EXPECT_TRUE(chained == keys[i].rotation || chained == -keys[i].rotation);
            if (interpolation == RotationInterpolation::Euler) {
                EXPECT_NEAR(angularDistance(track.at(keys[i].frame), chained), 0, 1e-12);
            } else {
                EXPECT_EQ(track.at(keys[i].frame), chained) << "key " << i;
            }
        }
    }
}

TEST(RotationTrack, ChainsEveryKeyOntoThePreviousOnesHemisphere) {
    Random random(28);
    const RotationTrack track(randomKeys(random, 50), RotationInterpolation::Slerp);
    for (std::size_t i = 1; i < track.keys().size(); ++i)
        EXPECT_GE(dot(track.keys()[i - 1].rotation, track.keys()[i].rotation), 0) << "key " << i;
}

TEST(RotationTrack, ReturnsUnitQuaternions) {
    Random random(29);
    for (RotationInterpolation interpolation : kAllInterpolations) {
        const std::vector<RotationKey> keys = randomKeys(random, 6);
        const RotationTrack track(keys, interpolation);
        for (int n = 0; n < 500; ++n) {
            const Quaternion q = track.at(random.uniform(keys.front().frame, keys.back().frame));
            ASSERT_NEAR(length(q), 1.0, 1e-15) << q;
        }
    }
}

TEST(RotationTrack, SquadPassesThroughEveryKey) {
    Random random(30);
    const std::vector<RotationKey> keys = randomKeys(random, 6);
    const RotationTrack track(keys, RotationInterpolation::Squad);
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const double f = keys[i].frame;
        EXPECT_NEAR(angularDistance(track.at(f), keys[i].rotation), 0, 1e-12);
        // Both neighbouring segments end at the key: 1e-9 of a frame away, within 1e-6 radians.
        if (i > 0) {
            EXPECT_LT(angularDistance(track.at(f - 1e-9), keys[i].rotation), 1e-6);
        }
        if (i + 1 < keys.size()) {
            EXPECT_LT(angularDistance(track.at(f + 1e-9), keys[i].rotation), 1e-6);
        }
    }
}

TEST(RotationTrack, SquadHasContinuousAngularVelocityAtInnerKeys) {
    Random random(31);
    // Evenly spaced keys: Shoemake's control points make the curve C1 in its segment parameter,
    // which is C1 in frames when every segment is equally long.
    const std::vector<RotationKey> keys = randomKeys(random, 6, 10.0);
    const RotationTrack squad(keys, RotationInterpolation::Squad);
    const RotationTrack slerp(keys, RotationInterpolation::Slerp);
    const double h = 1e-4;
    // The jump in angular velocity (rotation vector per frame) across frame f, relative to
    // the speed just before it.
    const auto relativeJump = [&](const RotationTrack& track, double f) {
        const Vec3 left = relativeRotationVector(track.at(f - h), track.at(f)) / h;
        const Vec3 right = relativeRotationVector(track.at(f), track.at(f + h)) / h;
        return length(right - left) / length(left);
    };
    for (std::size_t i = 1; i + 1 < keys.size(); ++i) {
        EXPECT_LT(relativeJump(squad, keys[i].frame), 1e-3) << "key " << i;
        // The same measure sees the corner slerp turns at a key.
        EXPECT_GT(relativeJump(slerp, keys[i].frame), 0.05) << "key " << i;
    }
}

TEST(RotationTrack, SquadOfTwoKeysEasesAlongTheSlerpArc) {
    // With two keys (ends duplicated) q1 = q0 e^v gives s0 = q0 e^(-v/4), s1 = q0 e^(5v/4): all
    // on slerp's great circle, and squad(t) = q0 e^(g(t) v) with g(t) = t + t (1 - t) (t - 1/2):
    // slerp's path, eased in and out (g'(0) = 1/2), equal to slerp at t = 1/2.
    Random random(32);
    for (int n = 0; n < 100; ++n) {
        const Quaternion q0 = random.rotation();
        const Vec3 axis = random.direction();
        const double theta = random.uniform(0.05, 3.1);
        const Quaternion q1 = turn(axis, theta) * q0;
        const RotationTrack squad = twoKeys(q0, q1, RotationInterpolation::Squad);
        const RotationTrack slerp = twoKeys(q0, q1, RotationInterpolation::Slerp);
        for (double t : {0.1, 0.25, 0.5, 0.8, 0.97}) {
            const double g = t + t * (1 - t) * (t - 0.5);
            EXPECT_NEAR(angularDistance(squad.at(100 * t), turn(axis, g * theta) * q0), 0, 1e-7);
            EXPECT_NEAR(angularDistance(squad.at(100 * t), slerp.at(100 * t)), theta * std::abs(g - t), 1e-12);
        }
        EXPECT_NEAR(angularDistance(squad.at(25), slerp.at(25)), theta * 3 / 64, 1e-12);
    }
}

TEST(RotationTrack, StepHoldsEachKeyUntilTheNext) {
    Random random(33);
    const std::vector<RotationKey> keys = randomKeys(random, 4);
    const RotationTrack track(keys, RotationInterpolation::Step);
    for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
        const double f0 = keys[i].frame, f1 = keys[i + 1].frame;
        for (double f : {f0, std::lerp(f0, f1, 0.3), std::lerp(f0, f1, 0.99), std::nextafter(f1, f0)})
            EXPECT_EQ(track.at(f), track.keys()[i].rotation) << "frame " << f;
        EXPECT_EQ(track.at(f1), track.keys()[i + 1].rotation);
    }
}

// Extrinsic XYZ (q = qz qy qx) by Imath, independently of euler_angles.cpp.
Imath::Quatd imathEulerXyz(double x, double y, double z) {
    Imath::Quatd qx, qy, qz;
    qx.setAxisAngle(Imath::V3d(1, 0, 0), x);
    qy.setAxisAngle(Imath::V3d(0, 1, 0), y);
    qz.setAxisAngle(Imath::V3d(0, 0, 1), z);
    return qz * qy * qx;
}

double imathAngle(const Imath::Quatd& a, const Imath::Quatd& b) {
    return 2 * std::acos(std::min(1.0, std::abs(a ^ b) / (a.length() * b.length())));
}

RotationTrack eulerTrack(const EulerAngles& start, const EulerAngles& end, double endFrame = 10) {
    const EulerOrder order = EulerOrder::XYZ;
    const EulerConvention convention = EulerConvention::Extrinsic;
    return RotationTrack({{0, quaternionFromEuler(start, order, convention), start},
                          {endFrame, quaternionFromEuler(end, order, convention), end}},
                         RotationInterpolation::Euler, RotationPath::Shortest, {order, convention});
}

TEST(RotationTrack, EulerKeysAtGimbalLockReachOneRotationByDifferentPaths) {
    // At y = 90 degrees, extrinsic XYZ turns about x and z line up: (90, 90, 0) and (0, 90, -90)
    // are one rotation. Blending the angles from (0, 0, 0) still takes two different paths.
    const double q = kPi / 4, h = kPi / 2;
    const RotationTrack a = eulerTrack({0, 0, 0}, {h, h, 0});
    const RotationTrack b = eulerTrack({0, 0, 0}, {0, h, -h});
    EXPECT_NEAR(angularDistance(a.at(10), b.at(10)), 0, 1e-12);
    const double apart = imathAngle(imathEulerXyz(q, q, 0), imathEulerXyz(0, q, -q));
    EXPECT_GT(apart, degreesToRadians(30));  // 33.7 degrees
    EXPECT_NEAR(angularDistance(a.at(5), b.at(5)), apart, 1e-12);
    // And neither is slerp's mid-way rotation, which turns half the angle about one axis.
    const Imath::Quatd end = imathEulerXyz(h, h, 0);
    const double fromSlerp = imathAngle(imathEulerXyz(q, q, 0), Imath::slerpShortestArc(Imath::Quatd(), end, 0.5));
    EXPECT_GT(fromSlerp, degreesToRadians(15));  // 19.5 degrees: the end is a 120-degree turn
    const RotationTrack slerp = twoKeys(a.at(0), a.at(10), RotationInterpolation::Slerp, RotationPath::Shortest, 0, 10);
    EXPECT_NEAR(angularDistance(a.at(5), slerp.at(5)), fromSlerp, 1e-12);
}

TEST(RotationTrack, EulerKeysFrom0To360DegreesMakeAFullTurn) {
    const RotationTrack track = eulerTrack({0, 0, 0}, {0, 2 * kPi, 0}, 8);
    const Vec3 y{0, 1, 0};
    EXPECT_FALSE(track.isConstant());
    EXPECT_NEAR(angularDistance(track.at(2), turn(y, kPi / 2)), 0, 1e-12);
    EXPECT_NEAR(angularDistance(track.at(4), Quaternion::identity()), kPi, 1e-12);
    EXPECT_NEAR(angularDistance(track.at(6), turn(y, -kPi / 2)), 0, 1e-12);
    EXPECT_NEAR(angularDistance(track.at(8), Quaternion::identity()), 0, 1e-12);
    for (double step : frameSteps(track, 0, 8)) EXPECT_NEAR(step, kPi / 4, 1e-12);
    // The same two rotations slerped are one rotation (up to rounding in sin 180): no motion.
    const RotationTrack slerp =
        twoKeys(track.keys()[0].rotation, track.keys()[1].rotation, RotationInterpolation::Slerp);
    EXPECT_LT(angularDistance(slerp.at(50), Quaternion::identity()), 1e-15);
}

TEST(RotationTrack, EulerFromQuaternionKeysUnwrapsToTheShortWay) {
    // Derived angles are 170 and -170 degrees about x; unwrapped, the blend turns 20 degrees
    // through 180, not 340 back through 0.
    const EulerSequence xyz{EulerOrder::XYZ, EulerConvention::Extrinsic};
    const RotationTrack track({{0, quaternionFromEulerDegrees({170, 0, 0}, xyz.order, xyz.convention), std::nullopt},
                               {20, quaternionFromEulerDegrees({-170, 0, 0}, xyz.order, xyz.convention), std::nullopt}},
                              RotationInterpolation::Euler, RotationPath::Shortest, xyz);
    EXPECT_NEAR(angularDistance(track.at(10), turn({1, 0, 0}, kPi)), 0, 1e-12);
    for (double step : frameSteps(track, 0, 20)) EXPECT_NEAR(step, degreesToRadians(1), 1e-12);
}

TEST(RotationTrack, EulerIntrinsicIsExtrinsicInReverseOrder) {
    const EulerAngles start{0.3, -1.1, 2.0}, end{-0.4, 0.9, -2.5};
    const auto track = [&](EulerSequence s) {
        return RotationTrack({{0, quaternionFromEuler(start, s.order, s.convention), start},
                              {1, quaternionFromEuler(end, s.order, s.convention), end}},
                             RotationInterpolation::Euler, RotationPath::Shortest, s);
    };
    const RotationTrack extrinsic = track({EulerOrder::XYZ, EulerConvention::Extrinsic});
    const RotationTrack intrinsic = track({EulerOrder::ZYX, EulerConvention::Intrinsic});
    EXPECT_NEAR(angularDistance(extrinsic.at(0.4), intrinsic.at(0.4)), 0, 1e-14);
    // Each sequence composes the blended angles its own way.
    const EulerAngles mid{std::lerp(start.x, end.x, 0.4), std::lerp(start.y, end.y, 0.4),
                          std::lerp(start.z, end.z, 0.4)};
    for (EulerOrder order : {EulerOrder::XYZ, EulerOrder::YZX, EulerOrder::ZXY})
        for (EulerConvention convention : {EulerConvention::Extrinsic, EulerConvention::Intrinsic})
            EXPECT_NEAR(
                angularDistance(track({order, convention}).at(0.4), quaternionFromEuler(mid, order, convention)), 0,
                1e-14);
    EXPECT_GT(angularDistance(extrinsic.at(0.4), track({EulerOrder::XYZ, EulerConvention::Intrinsic}).at(0.4)), 0.03);
}

TEST(RotationTrack, IsConstantWhenEveryKeyIsOneRotation) {
    Random random(34);
    const Quaternion q = random.rotation();
    EXPECT_TRUE(RotationTrack(q).isConstant());
    EXPECT_EQ(RotationTrack(q).at(123.5), q);
    for (RotationInterpolation interpolation : kAllInterpolations) {
        const RotationTrack track({{0, q, std::nullopt}, {3, -q, std::nullopt}, {7, q, std::nullopt}}, interpolation);
        EXPECT_TRUE(track.isConstant());
        for (double f = -1; f < 8; f += 0.3) ASSERT_EQ(track.at(f), track.at(0));
    }
    EXPECT_FALSE(twoKeys(q, random.rotation(), RotationInterpolation::Step).isConstant());
    // The long way between equal keys is a full turn.
    const RotationTrack fullTurn = twoKeys(q, q, RotationInterpolation::Slerp, RotationPath::Long);
    EXPECT_FALSE(fullTurn.isConstant());
    EXPECT_NEAR(angularDistance(fullTurn.at(50), q), kPi, 1e-12);
}

TEST(RotationTrack, RejectsKeysThatBreakTheContract) {
    const Quaternion q = Quaternion::identity();
    const auto make = [](std::vector<RotationKey> keys, RotationInterpolation i = RotationInterpolation::Slerp,
                         RotationPath path = RotationPath::Shortest) {
        return RotationTrack(std::move(keys), i, path);
    };
    EXPECT_THROW(make({}), std::invalid_argument);
    EXPECT_THROW(make({{1, q, {}}, {1, q, {}}}), std::invalid_argument);
    EXPECT_THROW(make({{1, q, {}}, {0, q, {}}}), std::invalid_argument);
    EXPECT_THROW(make({{INFINITY, q, {}}}), std::invalid_argument);
    EXPECT_THROW(make({{0, Quaternion(0, 0, 0, 1.1), {}}}), std::invalid_argument);
    EXPECT_THROW(make({{0, Quaternion(0, 0, 0, 0), {}}}), std::invalid_argument);
    EXPECT_THROW(make({{0, Quaternion(NAN, 0, 0, 1), {}}}), std::invalid_argument);
    EXPECT_THROW(make({{0, q, EulerAngles{NAN, 0, 0}}}, RotationInterpolation::Euler), std::invalid_argument);
    EXPECT_THROW(make({{0, q, {}}}, RotationInterpolation::Nlerp, RotationPath::Long), std::invalid_argument);
    EXPECT_THROW(make({{0, q, {}}}, static_cast<RotationInterpolation>(9)), std::invalid_argument);
    EXPECT_THROW(RotationTrack(q).at(NAN), MathError);
    // Unit to rounding is unit, and keeps its bits.
    const Quaternion rounded = normalize(Quaternion(1, 2, 3, 4));
    EXPECT_EQ(RotationTrack(rounded).at(0), rounded);
}

}  // namespace
}  // namespace versor
