#include "renderer/math/euler_angles.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "renderer/core/error.h"
#include "tests/unit/math/rotation_test_support.h"

namespace versor {
namespace {

using rotation_test::expectMathError;
using rotation_test::expectNear;
using rotation_test::expectNearUpToSign;
using rotation_test::Random;

constexpr double kPi = std::numbers::pi;
constexpr std::array kOrders{EulerOrder::XYZ, EulerOrder::XZY, EulerOrder::YXZ,
                             EulerOrder::YZX, EulerOrder::ZXY, EulerOrder::ZYX};
constexpr std::array kConventions{EulerConvention::Extrinsic, EulerConvention::Intrinsic};

// The axes of an order, as indices 0, 1, 2 for X, Y, Z.
std::array<int, 3> axesOf(EulerOrder order) {
    const std::string_view name = toString(order);
    return {name[0] - 'X', name[1] - 'X', name[2] - 'X'};
}

double angleAbout(const EulerAngles& a, int axis) { return axis == 0 ? a.x : axis == 1 ? a.y : a.z; }

Quaternion turn(int axis, double radians) {
    const Vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    return quaternionFromAxisAngle(axes[axis], radians);
}

EulerOrder reversed(EulerOrder order) {
    const std::string_view n = toString(order);
    for (EulerOrder o : kOrders) {
        const std::string_view m = toString(o);
        if (m[0] == n[2] && m[1] == n[1] && m[2] == n[0]) return o;
    }
    return order;
}

std::string describe(EulerOrder order, EulerConvention convention) {
    return std::string(convention == EulerConvention::Extrinsic ? "extrinsic " : "intrinsic ") +
           std::string(toString(order));
}

TEST(EulerAngles, ExtrinsicTurnsAboutFixedAxesFirstToLast) {
    Random random(31);
    for (int n = 0; n < 200; ++n) {
        const EulerAngles a{random.uniform(-kPi, kPi), random.uniform(-kPi, kPi), random.uniform(-kPi, kPi)};
        for (EulerOrder order : kOrders) {
            const auto [i, j, k] = axesOf(order);
            // Extrinsic ABC: q = qC * qB * qA (A applied first).
            const Quaternion expected =
                turn(k, angleAbout(a, k)) * turn(j, angleAbout(a, j)) * turn(i, angleAbout(a, i));
            expectNear(quaternionFromEuler(a, order, EulerConvention::Extrinsic), expected, 1e-15);
        }
    }
    // Extrinsic XYZ in words: 90 about the fixed X takes y to z, which the following 90 about
    // the fixed Z leaves alone; x is left alone by the X turn and taken to y by the Z turn.
    const Quaternion q = quaternionFromEulerDegrees({90, 0, 90}, EulerOrder::XYZ, EulerConvention::Extrinsic);
    expectNear(rotate(q, {0, 1, 0}), {0, 0, 1}, 1e-15);
    expectNear(rotate(q, {1, 0, 0}), {0, 1, 0}, 1e-15);
}

TEST(EulerAngles, IntrinsicTurnsAboutBodyAxesAndEqualsReversedExtrinsic) {
    Random random(32);
    for (int n = 0; n < 200; ++n) {
        const EulerAngles a{random.uniform(-kPi, kPi), random.uniform(-kPi, kPi), random.uniform(-kPi, kPi)};
        for (EulerOrder order : kOrders) {
            const auto [i, j, k] = axesOf(order);
            // Intrinsic ABC: q = qA * qB * qC.
            const Quaternion expected =
                turn(i, angleAbout(a, i)) * turn(j, angleAbout(a, j)) * turn(k, angleAbout(a, k));
            const Quaternion q = quaternionFromEuler(a, order, EulerConvention::Intrinsic);
            expectNear(q, expected, 1e-15);
            expectNear(q, quaternionFromEuler(a, reversed(order), EulerConvention::Extrinsic), 0);
        }
    }
    // Intrinsic XYZ in words: 90 about X, then about the body's Y, which now points along +z.
    const Quaternion q = quaternionFromEulerDegrees({90, 90, 0}, EulerOrder::XYZ, EulerConvention::Intrinsic);
    const Quaternion aboutWorldZ = quaternionFromAxisAngleDegrees({0, 0, 1}, 90);
    expectNearUpToSign(q, aboutWorldZ * quaternionFromAxisAngleDegrees({1, 0, 0}, 90), 1e-15);
}

TEST(EulerAngles, DegreesAreExactAtQuarterTurns) {
    EXPECT_EQ(quaternionFromEulerDegrees({180, 0, 0}, EulerOrder::XYZ, EulerConvention::Extrinsic),
              Quaternion(1, 0, 0, 0));
    const Quaternion q = quaternionFromEulerDegrees({0, 90, 0}, EulerOrder::ZXY, EulerConvention::Intrinsic);
    EXPECT_EQ(q, Quaternion(0, std::sqrt(0.5), 0, std::sqrt(0.5)));
    expectNear(quaternionFromEulerDegrees({10, 20, 30}, EulerOrder::YZX, EulerConvention::Extrinsic),
               quaternionFromEuler({10 * kPi / 180, 20 * kPi / 180, 30 * kPi / 180}, EulerOrder::YZX,
                                   EulerConvention::Extrinsic),
               1e-16);
}

TEST(EulerAngles, RotationsRoundTripForEveryOrderAndConvention) {
    Random random(33);
    for (int n = 0; n < 2000; ++n) {
        const Quaternion q = random.rotation();
        for (EulerOrder order : kOrders)
            for (EulerConvention convention : kConventions) {
                const EulerAngles a = toEuler(q, order, convention);
                const int middle = axesOf(order)[1];
                EXPECT_LE(std::abs(angleAbout(a, middle)), kPi / 2) << describe(order, convention);
                for (double angle : {a.x, a.y, a.z}) EXPECT_LE(std::abs(angle), kPi);
                expectNearUpToSign(quaternionFromEuler(a, order, convention), q, 1e-15);
                // q and -q are one rotation: one answer.
                const EulerAngles b = toEuler(-q, order, convention);
                EXPECT_EQ(a.x, b.x);
                EXPECT_EQ(a.y, b.y);
                EXPECT_EQ(a.z, b.z);
            }
    }
}

TEST(EulerAngles, AnglesRoundTripAwayFromGimbalLock) {
    Random random(34);
    for (int n = 0; n < 1000; ++n)
        for (EulerOrder order : kOrders)
            for (EulerConvention convention : kConventions) {
                const auto axes = axesOf(order);
                std::array<double, 3> perAxis{};
                perAxis[axes[0]] = random.uniform(-179, 179);
                perAxis[axes[1]] = random.uniform(-89, 89);
                perAxis[axes[2]] = random.uniform(-179, 179);
                const EulerAngles degrees{perAxis[0], perAxis[1], perAxis[2]};
                const EulerAngles back =
                    toEulerDegrees(quaternionFromEulerDegrees(degrees, order, convention), order, convention);
                EXPECT_NEAR(back.x, degrees.x, 1e-11) << describe(order, convention);
                EXPECT_NEAR(back.y, degrees.y, 1e-11) << describe(order, convention);
                EXPECT_NEAR(back.z, degrees.z, 1e-11) << describe(order, convention);
            }
}

// The course notes: after Rotate(90, 0,1,0), a Rotate(theta, 0,0,1) "is same as x rotation".
// In OpenGL the second call turns about the body's z, which the y quarter turn has laid onto
// the world x axis.
TEST(EulerAngles, GimbalLockMakesAZTurnActLikeAnXTurn) {
    const Quaternion quarterY = quaternionFromAxisAngleDegrees({0, 1, 0}, 90);
    for (const double theta : {10.0, 45.0, 123.0, -70.0}) {
        const Quaternion bodyZ = quarterY * quaternionFromAxisAngleDegrees({0, 0, 1}, theta);
        const Quaternion worldX = quaternionFromAxisAngleDegrees({1, 0, 0}, theta) * quarterY;
        EXPECT_NEAR(angularDistance(bodyZ, worldX), 0.0, 1e-15) << theta;
    }
    // So Euler triples lose a degree of freedom there: in extrinsic XYZ with y = 90, only x - z
    // matters, and two different triples give one rotation.
    const auto xyz = [](double x, double y, double z) {
        return quaternionFromEulerDegrees({x, y, z}, EulerOrder::XYZ, EulerConvention::Extrinsic);
    };
    EXPECT_NEAR(angularDistance(xyz(30, 90, 40), xyz(-10, 90, 0)), 0.0, 1e-15);
    EXPECT_NEAR(angularDistance(xyz(30, 90, 40), xyz(50, 90, 60)), 0.0, 1e-15);
    EXPECT_NEAR(angularDistance(xyz(30, -90, 40), xyz(70, -90, 0)), 0.0, 1e-15);  // x + z at -90
    EXPECT_GT(angularDistance(xyz(30, 80, 40), xyz(-10, 80, 0)), 0.1);            // not locked: differ
}

TEST(EulerAngles, GimbalLockGivesTheDocumentedAnswer) {
    // Third axis 0, the first takes the whole turn, the middle exactly +-90.
    const EulerAngles a =
        toEulerDegrees(quaternionFromEulerDegrees({30, 90, 40}, EulerOrder::XYZ, EulerConvention::Extrinsic),
                       EulerOrder::XYZ, EulerConvention::Extrinsic);
    EXPECT_NEAR(a.x, -10, 1e-12);
    EXPECT_EQ(a.y, 90);
    EXPECT_EQ(a.z, 0);
    Random random(35);
    for (int n = 0; n < 200; ++n)
        for (EulerOrder order : kOrders)
            for (EulerConvention convention : kConventions)
                for (const double middle : {90.0, -90.0}) {
                    const auto axes = axesOf(order);
                    std::array<double, 3> perAxis{};
                    perAxis[axes[0]] = random.uniform(-180, 180);
                    perAxis[axes[1]] = middle;
                    perAxis[axes[2]] = random.uniform(-180, 180);
                    const Quaternion q =
                        quaternionFromEulerDegrees({perAxis[0], perAxis[1], perAxis[2]}, order, convention);
                    const EulerAngles back = toEulerDegrees(q, order, convention);
                    EXPECT_EQ(angleAbout(back, axes[2]), 0.0) << describe(order, convention);
                    EXPECT_EQ(angleAbout(back, axes[1]), middle) << describe(order, convention);
                    expectNearUpToSign(quaternionFromEulerDegrees(back, order, convention), q, 1e-15);
                }
}

// The course notes: (x, y, z) = (180, 0, 0) and (0, 180, 180) reach one orientation.
TEST(EulerAngles, DifferentTriplesCanBeOneRotation) {
    for (EulerOrder order : kOrders)
        for (EulerConvention convention : kConventions) {
            const Quaternion a = quaternionFromEulerDegrees({180, 0, 0}, order, convention);
            const Quaternion b = quaternionFromEulerDegrees({0, 180, 180}, order, convention);
            EXPECT_EQ(angularDistance(a, b), 0.0) << describe(order, convention);
            // Both are exactly the half turn about x (as i or -i, depending on the order).
            expectNearUpToSign(a, {1, 0, 0, 0}, 0);
            expectNearUpToSign(b, {1, 0, 0, 0}, 0);
        }
}

TEST(EulerAngles, RejectsNonFiniteAnglesAndQuaternions) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    expectMathError(
        [&] {
            quaternionFromEuler({0, nan, 0}, EulerOrder::XYZ, EulerConvention::Extrinsic);
        },
        "quaternionFromEuler", "(0, nan, 0)");
    expectMathError(
        [&] {
            quaternionFromEulerDegrees({std::numeric_limits<double>::infinity(), 0, 0}, EulerOrder::ZYX,
                                       EulerConvention::Intrinsic);
        },
        "quaternionFromEulerDegrees", "inf");
    expectMathError(
        [&] {
            toEuler(Quaternion{0, 0, 0, 0}, EulerOrder::XYZ, EulerConvention::Extrinsic);
        },
        "toEuler", "[0, 0, 0, 0]");
}

}  // namespace
}  // namespace versor
