#include "renderer/math/quaternion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "renderer/core/error.h"
#include "tests/unit/math/rotation_test_support.h"

namespace versor {
namespace {

using rotation_test::expectMathError;
using rotation_test::expectNear;
using rotation_test::expectNearUpToSign;
using rotation_test::Random;

constexpr double kPi = std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

const Quaternion kI{1, 0, 0, 0}, kJ{0, 1, 0, 0}, kK{0, 0, 1, 0}, kOne{0, 0, 0, 1};

// Rodrigues' formula, an independent reference for "rotate p about unit u by angle".
Vec3 rodrigues(const Vec3& u, double angle, const Vec3& p) {
    return p * std::cos(angle) + cross(u, p) * std::sin(angle) + u * (dot(u, p) * (1 - std::cos(angle)));
}

// --- The course notes' statements ---

TEST(Quaternion, MultiplicationTableOfIJK) {
    EXPECT_EQ(kI * kI, -kOne);
    EXPECT_EQ(kJ * kJ, -kOne);
    EXPECT_EQ(kK * kK, -kOne);
    EXPECT_EQ(kI * kJ * kK, -kOne);
    EXPECT_EQ(kI * kJ, kK);
    EXPECT_EQ(kJ * kI, -kK);
    EXPECT_EQ(kJ * kK, kI);
    EXPECT_EQ(kK * kJ, -kI);
    EXPECT_EQ(kK * kI, kJ);
    EXPECT_EQ(kI * kK, -kJ);
    for (const Quaternion& q : {kI, kJ, kK, kOne}) {
        EXPECT_EQ(kOne * q, q);
        EXPECT_EQ(q * kOne, q);
    }
}

TEST(Quaternion, ProductMatchesTheLectureFormula) {
    Random random(1);
    for (int n = 0; n < 1000; ++n) {
        const Quaternion q{random.vector(3), random.uniform(-3, 3)}, r{random.vector(3), random.uniform(-3, 3)};
        // QR = (q_v x r_v + r_w q_v + q_w r_v, q_w r_w - q_v . r_v)
        const Vec3 qv = q.vectorPart(), rv = r.vectorPart();
        const Quaternion expected{cross(qv, rv) + r.w * qv + q.w * rv, q.w * r.w - dot(qv, rv)};
        expectNear(q * r, expected, 1e-14);
    }
}

TEST(Quaternion, AdditionScalingAndComponentAccess) {
    const Quaternion a{1, 2, 3, 4}, b{0.5, -1, 2, -3};
    EXPECT_EQ(a + b, Quaternion(1.5, 1, 5, 1));
    EXPECT_EQ(a - b, Quaternion(0.5, 3, 1, 7));
    EXPECT_EQ(2.0 * a, Quaternion(2, 4, 6, 8));
    EXPECT_EQ(a * 2.0, 2.0 * a);
    EXPECT_EQ(a / 2.0, Quaternion(0.5, 1, 1.5, 2));
    EXPECT_EQ(-a, Quaternion(-1, -2, -3, -4));
    EXPECT_EQ(a[0], 1);
    EXPECT_EQ(a[3], 4);  // storage order [x, y, z, w]: scalar last
    EXPECT_EQ(a.vectorPart(), Vec3(1, 2, 3));
    EXPECT_EQ(dot(a, b), 0.5 - 2 + 6 - 12);
    EXPECT_EQ(Quaternion(), Quaternion::identity());
    EXPECT_EQ(Quaternion::identity(), kOne);
    EXPECT_EQ(Quaternion::pure({1, 2, 3}), Quaternion(1, 2, 3, 0));
    EXPECT_EQ(toString(Quaternion(1, 0, 0.5, -2)), "[1, 0, 0.5, -2]");
}

TEST(Quaternion, TimesConjugateIsTheNormBothWays) {
    Random random(2);
    for (int n = 0; n < 1000; ++n) {
        const Quaternion q{random.vector(2), random.uniform(-2, 2)};
        const double norm = lengthSquared(q);
        expectNear(q * conjugate(q), {0, 0, 0, norm}, 1e-14);
        expectNear(conjugate(q) * q, {0, 0, 0, norm}, 1e-14);
        EXPECT_NEAR(length(q), std::sqrt(norm), 1e-15);
    }
}

TEST(Quaternion, InverseUndoesTheProductOnBothSides) {
    Random random(3);
    for (int n = 0; n < 1000; ++n) {
        const double scale = std::pow(10.0, random.uniform(-3, 3));
        const Quaternion q = scale * Quaternion{random.vector(), random.uniform(-1, 1)};
        expectNear(q * inverse(q), kOne, 1e-14);
        expectNear(inverse(q) * q, kOne, 1e-14);
    }
    // Far outside the range where the squared length is a normal double.
    for (const double scale : {1e-200, 1e200}) {
        const Quaternion q = scale * Quaternion{1, -2, 3, 4};
        expectNear(q * inverse(q), kOne, 1e-15);
    }
    const Quaternion unit = normalize(Quaternion{1, 2, 3, 4});
    expectNear(inverse(unit), conjugate(unit), 2.3e-16);
}

TEST(Quaternion, NormalizeGivesUnitLengthAtAnyScale) {
    const Quaternion direction{0.5, -0.5, 0.5, 0.5};
    for (const double scale : {1e-310, 1e-200, 1e-100, 1e-3, 1.0, 7.0, 1e100, 1e200, 1e300}) {
        EXPECT_EQ(normalize(scale * direction), direction) << "scale " << scale;  // equal halves: exact
    }
    // Powers of two keep scale * direction exact, even subnormal, so its length is known.
    for (const double scale : {0x1p-1060, 0x1p-1030, 0x1p-700, 0x1p-510, 0x1p510, 0x1p700, 0x1p1020}) {
        EXPECT_EQ(length(scale * direction), scale) << "scale " << scale;
        EXPECT_EQ(normalize(scale * Quaternion{3, 0, 0, 4}), Quaternion(0.6, 0, 0, 0.8)) << "scale " << scale;
    }
    Random random(4);
    for (int n = 0; n < 1000; ++n) {
        const Quaternion q{random.vector(10), random.uniform(-10, 10)};
        EXPECT_NEAR(length(normalize(q)), 1.0, 2.3e-16);
    }
}

TEST(Quaternion, NormalizingZeroIsAMathErrorNamingIt) {
    expectMathError([] { normalize(Quaternion{0, 0, 0, 0}); }, "normalize", "[0, 0, 0, 0]", "zero length");
    expectMathError([] { normalize(Quaternion{0, 0, 0, 0}, "slerp: first key"); }, "slerp: first key");
    expectMathError([] { inverse(Quaternion{0, 0, 0, 0}); }, "inverse", "[0, 0, 0, 0]");
}

TEST(Quaternion, NonFiniteComponentsAreAMathError) {
    expectMathError([] { normalize(Quaternion{kNaN, 0, 0, 1}); }, "[nan, 0, 0, 1]", "non-finite");
    expectMathError([] { normalize(Quaternion{0, kInf, 0, 1}); }, "[0, inf, 0, 1]", "non-finite");
    expectMathError([] { inverse(Quaternion{0, 0, -kInf, 1}); }, "inverse", "-inf");
    expectMathError([] { log(Quaternion{0, 0, 0, kNaN}); }, "log");
    expectMathError([] { exp(Quaternion{kNaN, 0, 0, 0}); }, "exp");
    expectMathError([] { pow(Quaternion{0, 0, 0, 0}, 2.0); }, "pow");
    expectMathError([] { pow(Quaternion{0, 0, 0, 1}, kNaN); }, "pow", "exponent");
    expectMathError([] { toAxisAngle(Quaternion{0, 0, 0, 0}); }, "toAxisAngle");
    expectMathError([] { rotateBySandwich(Quaternion{0, 0, 0, 0}, {1, 0, 0}); }, "rotateBySandwich");
    expectMathError([] { angularDistance(Quaternion{}, Quaternion{kNaN, 0, 0, 1}); }, "angularDistance");
}

TEST(Quaternion, SandwichRotatesAboutTheAxisByTwicePhi) {
    Random random(5);
    for (int n = 0; n < 2000; ++n) {
        const Vec3 u = random.direction(), p = random.vector(2);
        const double phi = random.uniform(-kPi, kPi);
        const Quaternion q{std::sin(phi) * u, std::cos(phi)};  // the notes' (sin(phi) u, cos(phi))
        expectNear(rotateBySandwich(q, p), rodrigues(u, 2 * phi, p), 1e-14);
    }
}

TEST(Quaternion, QuarterTurnAboutZTakesXToYRightHanded) {
    // Within an ulp of 1: sqrt(1/2) squared is not exactly 1/2.
    const Quaternion q = quaternionFromAxisAngleDegrees({0, 0, 1}, 90);
    expectNear(rotate(q, {1, 0, 0}), {0, 1, 0}, 2.3e-16);
    expectNear(rotate(q, {0, 1, 0}), {-1, 0, 0}, 2.3e-16);
    expectNear(rotate(quaternionFromAxisAngleDegrees({1, 0, 0}, 90), {0, 1, 0}), {0, 0, 1}, 2.3e-16);
    expectNear(rotate(quaternionFromAxisAngleDegrees({0, 1, 0}, 90), {0, 0, 1}), {1, 0, 0}, 2.3e-16);
}

TEST(Quaternion, FastRotateEqualsTheSandwich) {
    Random random(6);
    for (int n = 0; n < 5000; ++n) {
        const Quaternion q = random.rotation();
        const Vec3 v = random.vector(3);
        expectNear(rotate(q, v), rotateBySandwich(q, v), 1e-14);
    }
}

TEST(Quaternion, SandwichDoesNotDependOnLength) {
    Random random(7);
    for (int n = 0; n < 500; ++n) {
        const Quaternion q = random.rotation();
        const Vec3 v = random.vector();
        expectNear(rotateBySandwich(random.uniform(0.01, 100) * q, v), rotate(q, v), 1e-14);
    }
}

TEST(Quaternion, ConcatenationAppliesQ1ThenQ2ThenQ3) {
    Random random(8);
    for (int n = 0; n < 1000; ++n) {
        const Quaternion q1 = random.rotation(), q2 = random.rotation(), q3 = random.rotation();
        const Vec3 p = random.vector(2);
        // (Q3 Q2 Q1) P' (Q1^-1 Q2^-1 Q3^-1), literally.
        const Quaternion sandwich = (q3 * q2 * q1) * Quaternion::pure(p) * (inverse(q1) * inverse(q2) * inverse(q3));
        const Vec3 stepByStep = rotate(q3, rotate(q2, rotate(q1, p)));
        expectNear(sandwich.vectorPart(), stepByStep, 1e-14);
        EXPECT_NEAR(sandwich.w, 0.0, 1e-14);
        expectNear(rotate(q3 * q2 * q1, p), stepByStep, 1e-14);
    }
}

TEST(Quaternion, AxisAngleRoundTrips) {
    Random random(9);
    for (int n = 0; n < 2000; ++n) {
        const Vec3 axis = random.direction();
        const double angle = random.uniform(1e-6, kPi - 1e-6);
        const Quaternion q = quaternionFromAxisAngle(random.uniform(0.1, 10) * axis, angle);
        EXPECT_NEAR(length(q), 1.0, 2.3e-16);
        const AxisAngle back = toAxisAngle(q);
        EXPECT_NEAR(back.radians, angle, 1e-14);
        expectNear(back.axis, axis, 1e-9);  // the axis is ill-conditioned only as angle -> 0
        // -q is the same rotation: same axis and angle.
        const AxisAngle negated = toAxisAngle(-q);
        EXPECT_NEAR(negated.radians, angle, 1e-14);
        expectNear(negated.axis, axis, 1e-9);
    }
}

TEST(Quaternion, AxisAngleAngleIsInZeroToPiAndIdentityHasAxisX) {
    const AxisAngle identity = toAxisAngle(Quaternion::identity());
    EXPECT_EQ(identity.axis, Vec3(1, 0, 0));
    EXPECT_EQ(identity.radians, 0.0);
    EXPECT_EQ(toAxisAngle(-Quaternion::identity()).radians, 0.0);
    // 270 degrees about +z is 90 degrees about -z.
    const AxisAngle a = toAxisAngle(quaternionFromAxisAngleDegrees({0, 0, 1}, 270));
    EXPECT_NEAR(a.degrees(), 90.0, 1e-12);
    expectNear(a.axis, {0, 0, -1}, 1e-15);
    Random random(10);
    for (int n = 0; n < 1000; ++n) {
        const Quaternion q = random.rotation();
        const AxisAngle aa = toAxisAngle(q);
        EXPECT_GE(aa.radians, 0.0);
        EXPECT_LE(aa.radians, kPi);
        expectNearUpToSign(quaternionFromAxisAngle(aa.axis, aa.radians), q, 1e-15);
    }
}

TEST(Quaternion, AxisAngleInDegreesIsExactAtQuarterTurns) {
    EXPECT_EQ(quaternionFromAxisAngleDegrees({1, 0, 0}, 180), Quaternion(1, 0, 0, 0));
    EXPECT_EQ(quaternionFromAxisAngleDegrees({0, 2, 0}, 360), Quaternion(0, 0, 0, -1));
    EXPECT_EQ(quaternionFromAxisAngleDegrees({0, 0, 1}, -180), Quaternion(0, 0, -1, 0));
    const Quaternion quarter = quaternionFromAxisAngleDegrees({0, 0, 1}, 90);
    EXPECT_EQ(quarter.z, quarter.w);
    EXPECT_EQ(quarter.z, std::sqrt(0.5));
    EXPECT_NEAR(toAxisAngle(quarter).degrees(), 90.0, 1e-13);
    expectNear(quaternionFromAxisAngleDegrees({1, 1, 0}, 57.3), quaternionFromAxisAngle({1, 1, 0}, 57.3 * kPi / 180),
               1e-16);
}

TEST(Quaternion, AxisAngleRejectsZeroAxisAndNonFiniteValues) {
    expectMathError([] { quaternionFromAxisAngle({0, 0, 0}, 1.0); }, "quaternionFromAxisAngle", "axis", "(0, 0, 0)");
    expectMathError([] { quaternionFromAxisAngle({kNaN, 0, 1}, 1.0); }, "axis", "nan");
    expectMathError([] { quaternionFromAxisAngle({0, 0, 1}, kInf); }, "angle", "inf");
    expectMathError([] { quaternionFromAxisAngleDegrees({0, 0, 1}, kNaN); }, "quaternionFromAxisAngleDegrees");
    // A tiny but non-zero axis is a direction like any other.
    expectNear(quaternionFromAxisAngle({0, 0, 1e-300}, kPi), {0, 0, 1, std::cos(kPi / 2)}, 0);
}

// --- Polar form ---

TEST(Quaternion, ExpOfAPureQuaternionIsTheLecturePolarForm) {
    Random random(11);
    for (int n = 0; n < 1000; ++n) {
        const Vec3 u = random.direction();
        const double phi = random.uniform(-4, 4);
        expectNear(exp(Quaternion::pure(phi * u)), {std::sin(phi) * u, std::cos(phi)}, 1e-15);
    }
    EXPECT_EQ(exp(Quaternion{0, 0, 0, 0}), kOne);
    expectNear(exp(Quaternion{0, 0, 0, 1}), {0, 0, 0, std::numbers::e}, 1e-15);
}

TEST(Quaternion, ExpAndLogInvertEachOther) {
    Random random(12);
    for (int n = 0; n < 2000; ++n) {
        const Quaternion q = random.rotation();
        const Quaternion l = log(q);
        EXPECT_NEAR(l.w, 0.0, 2.3e-16);  // unit: ln|q| = 0, the log is pure
        expectNear(exp(l), q, 1e-15);
        const Quaternion v = Quaternion::pure(random.direction() * random.uniform(0, kPi - 1e-6));
        expectNear(log(exp(v)), v, 1e-14);
        // General (non-unit) quaternions too.
        const Quaternion g = random.uniform(0.1, 10) * q;
        expectNear(exp(log(g)), g, 1e-14 * length(g));
    }
}

TEST(Quaternion, LogIsAccurateNearTheIdentity) {
    const Vec3 u = normalize(Vec3{1, 2, 3});
    for (const double phi : {1e-3, 1e-8, 1e-12, 1e-20, 1e-300}) {
        const Quaternion q{std::sin(phi) * u, std::cos(phi)};
        const Quaternion l = log(q);
        EXPECT_NEAR(std::hypot(l.x, l.y, l.z) / phi, 1.0, 1e-15) << phi;
        expectNear(l.vectorPart() / phi, u, 1e-15);
        EXPECT_EQ(l.w, 0.0);
    }
    EXPECT_EQ(log(kOne), Quaternion(0, 0, 0, 0));
}

TEST(Quaternion, LogIsAccurateNearMinusOne) {
    const Vec3 u = normalize(Vec3{-3, 1, 2});
    for (const double epsilon : {1e-3, 1e-8, 1e-12, 1e-20}) {
        const double phi = kPi - epsilon;
        // sin(phi) = sin(epsilon), exactly representable where cos(phi) rounds to -1.
        const Quaternion q{std::sin(epsilon) * u, -std::cos(epsilon)};
        const Quaternion l = log(q);
        EXPECT_NEAR(length(l.vectorPart()), phi, 1e-15) << epsilon;
        expectNear(normalize(l.vectorPart()), u, 1e-15);
    }
    // Exactly -1: every axis is right; the documented one is +x.
    expectNear(log(-kOne), {kPi, 0, 0, 0}, 0);
}

TEST(Quaternion, PowersAddTheirExponents) {
    Random random(13);
    for (int n = 0; n < 2000; ++n) {
        const Quaternion q = random.rotation();
        const double a = random.uniform(-3, 3), b = random.uniform(-3, 3);
        expectNear(pow(q, a) * pow(q, b), pow(q, a + b), 1e-14);
    }
}

TEST(Quaternion, PowScalesTheRotationAngle) {
    Random random(14);
    for (int n = 0; n < 1000; ++n) {
        Quaternion q = random.rotation();
        if (q.w < 0) q = -q;
        expectNear(pow(q, 1.0), q, 1e-15);
        expectNear(pow(q, 0.0), kOne, 0);
        expectNear(pow(q, -1.0), conjugate(q), 1e-15);
        const Quaternion half = pow(q, 0.5);
        expectNear(half * half, q, 1e-15);
        EXPECT_NEAR(toAxisAngle(half).radians, 0.5 * toAxisAngle(q).radians, 1e-14);
    }
    // Non-unit: |q|^a scales too.
    expectNear(pow(Quaternion{0, 0, 0, 4}, 0.5), {0, 0, 0, 2}, 0);
}

TEST(Quaternion, AngularDistanceTreatsQAndMinusQAsOneRotation) {
    Random random(15);
    for (int n = 0; n < 2000; ++n) {
        const Quaternion q = random.rotation();
        EXPECT_EQ(angularDistance(q, q), 0.0);
        EXPECT_EQ(angularDistance(q, -q), 0.0);
        const Vec3 axis = random.direction();
        const double angle = random.uniform(0, kPi);
        const Quaternion turned = q * quaternionFromAxisAngle(axis, angle);
        EXPECT_NEAR(angularDistance(q, turned), angle, 1e-14);
        EXPECT_NEAR(angularDistance(-turned, 3.0 * q), angle, 1e-14);
    }
}

TEST(Quaternion, AngularDistanceIsAccurateForNearlyEqualRotations) {
    // The identity and (s, 0, 0, c): the exact rotation angle of the latter is 2 atan2(s, c),
    // whereas 2 acos(dot) = 2 acos(c) is 0 once c rounds to 1 (angle below ~2e-8).
    for (const double angle : {1e-6, 1e-9, 1e-12, 1e-15}) {
        const Quaternion turned{std::sin(angle / 2), 0, 0, std::cos(angle / 2)};
        EXPECT_NEAR(angularDistance(Quaternion::identity(), turned) / angle, 1.0, 1e-15) << angle;
        EXPECT_NEAR(angularDistance(turned, -Quaternion::identity()) / angle, 1.0, 1e-15) << angle;
    }
    // Any pair: here the product's own rounding (1e-16 of a half-angle of 5e-9) limits the check.
    const Quaternion q = normalize(Quaternion{0.1, -0.7, 0.3, 0.5});
    for (const double angle : {1e-6, 1e-8}) {
        const Quaternion turned = q * quaternionFromAxisAngle({0, 1, 0}, angle);
        EXPECT_NEAR(angularDistance(q, turned) / angle, 1.0, 1e-6) << angle;
    }
}

}  // namespace
}  // namespace versor
