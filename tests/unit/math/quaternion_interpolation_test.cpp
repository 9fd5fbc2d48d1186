#include "renderer/math/quaternion_interpolation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "renderer/core/error.h"
#include "tests/unit/math/rotation_test_support.h"

namespace versor {
namespace {

using rotation_test::expectMathError;
using rotation_test::expectNear;
using rotation_test::expectNearUpToSign;
using rotation_test::Random;

constexpr double kPi = std::numbers::pi;
// How far from 1 the length of a normalized result may be: dividing four components by their
// rounded length, then measuring that length again, costs up to ~2 ulps.
constexpr double kUnit = 4.5e-16;

// b turned from a by `angle` about a random axis: a pair whose rotation angle is `angle`.
Quaternion turnedBy(Random& random, const Quaternion& a, double angle) {
    return a * quaternionFromAxisAngle(random.direction(), angle);
}

// The worst deviation from constant angular speed along slerp(a, b, ., path) over random
// parameter pairs: |angle covered between t1 and t2 - |t2 - t1| * whole turn|.
template <typename Interpolate>
double worstSpeedError(Random& random, double wholeTurn, Interpolate&& interpolate) {
    double worst = 0;
    for (int n = 0; n < 20; ++n) {
        const double t1 = random.uniform(), t2 = random.uniform();
        const double covered = angularDistance(interpolate(t1), interpolate(t2));
        // Beyond a half turn apart, the distance measures the other way round.
        const double expected = std::abs(t2 - t1) * wholeTurn;
        if (expected > kPi) continue;
        worst = std::max(worst, std::abs(covered - expected));
    }
    return worst;
}

// --- slerp ---

TEST(Slerp, HitsBothEndsAndStaysUnitLength) {
    Random random(41);
    for (int n = 0; n < 2000; ++n) {
        const Quaternion a = random.rotation(), b = random.rotation();
        const Quaternion nearB = dot(a, b) < 0 ? -b : b;
        expectNear(slerp(a, b, 0.0), a, 2.3e-16);
        expectNear(slerp(a, b, 1.0), nearB, 1e-15);
        expectNear(slerp(a, b, 0.0, RotationPath::Long), a, 2.3e-16);
        expectNear(slerp(a, b, 1.0, RotationPath::Long), -nearB, 1e-15);
        for (const double t : {0.1, 0.5, 0.77, -0.5, 1.5}) EXPECT_NEAR(length(slerp(a, b, t)), 1.0, kUnit);
    }
}

TEST(Slerp, TakesTheShortestArc) {
    Random random(42);
    for (int n = 0; n < 500; ++n) {
        const Quaternion a = random.rotation(), b = random.rotation();
        const double shortest = angularDistance(a, b);
        // Walk the path in small steps: its length is the short angle, never more.
        double walked = 0;
        Quaternion previous = a;
        for (int step = 1; step <= 100; ++step) {
            const Quaternion next = slerp(a, b, step / 100.0);
            walked += angularDistance(previous, next);
            previous = next;
        }
        EXPECT_NEAR(walked, shortest, 1e-12);
        EXPECT_LE(shortest, kPi);
    }
}

TEST(Slerp, MovesAtConstantAngularSpeed) {
    Random random(43);
    for (int n = 0; n < 1000; ++n) {
        const Quaternion a = random.rotation(), b = random.rotation();
        const double whole = angularDistance(a, b);
        EXPECT_LE(worstSpeedError(random, whole, [&](double t) { return slerp(a, b, t); }), 1e-9);
        EXPECT_LE(
            worstSpeedError(random, 2 * kPi - whole, [&](double t) { return slerp(a, b, t, RotationPath::Long); }),
            1e-9);
    }
}

TEST(Slerp, KeepsConstantSpeedForNearlyEqualKeys) {
    // Exactly where an nlerp fallback (dot > 0.9995) would take over.
    Random random(44);
    for (int n = 0; n < 1000; ++n) {
        const Quaternion a = random.rotation();
        const double angle = random.uniform(1e-4, 0.0633);  // dot = cos(angle/2) > 0.9995
        const Quaternion b = turnedBy(random, a, angle);
        const double whole = angularDistance(a, b);
        EXPECT_LE(worstSpeedError(random, whole, [&](double t) { return slerp(a, b, t); }), 1e-9);
    }
    // The check has teeth: nlerp, the usual fallback, fails it at the wide end of that range.
    const Quaternion a = random.rotation(), b = turnedBy(random, a, 0.0633);
    EXPECT_GT(worstSpeedError(random, angularDistance(a, b), [&](double t) { return nlerp(a, b, t); }), 1e-7);
}

TEST(Slerp, StaysAccurateWhenTheDotIsWithin1e12OfOne) {
    Random random(45);
    for (const double oneMinusDot : {1e-12, 1e-14, 1e-16}) {
        const double angle = 4 * std::asin(std::sqrt(oneMinusDot / 2));  // 1 - cos(angle/2) = oneMinusDot
        for (int n = 0; n < 200; ++n) {
            const Quaternion a = random.rotation(), b = turnedBy(random, a, angle);
            const double whole = angularDistance(a, b);
            for (int k = 0; k < 10; ++k) {
                const double t1 = random.uniform(), t2 = random.uniform();
                const Quaternion s1 = slerp(a, b, t1), s2 = slerp(a, b, t2);
                ASSERT_TRUE(isFinite(s1) && isFinite(s2));
                EXPECT_NEAR(length(s1), 1.0, kUnit);
                // Relative to the tiny turn itself, up to the rounding of the results (~2e-16).
                EXPECT_NEAR(angularDistance(s1, s2), std::abs(t2 - t1) * whole, 1e-9 * whole + 4e-16);
                EXPECT_NEAR(angularDistance(a, s1), t1 * whole, 1e-9 * whole + 4e-16);
            }
        }
    }
}

TEST(Slerp, EqualsTheTextbookFormulaWhereItIsDefined) {
    Random random(46);
    int compared = 0;
    for (int n = 0; n < 4000; ++n) {
        const Quaternion a = random.rotation(), b = random.rotation();
        const double d = dot(a, b);
        if (d <= 0 || d > 1 - 1e-6) continue;  // the textbook form divides by sin(phi) -> 0
        for (const double t : {0.0, 0.2, 0.5, 0.9, 1.0}) expectNear(slerp(a, b, t), slerpTextbook(a, b, t), 1e-15);
        ++compared;
    }
    EXPECT_GT(compared, 1900);
}

TEST(Slerp, TextbookFormulaTakesTheLongPathWhenTheDotIsNegative) {
    Random random(56);
    int compared = 0;
    for (int n = 0; n < 4000; ++n) {
        const Quaternion a = random.rotation(), b = random.rotation();
        const double d = dot(a, b);
        // Away from phi = pi, where acos loses accuracy and the textbook coefficients blow up.
        if (d >= 0 || d < -0.9) continue;
        for (const double t : {0.0, 0.2, 0.5, 0.9, 1.0})
            expectNear(slerp(a, b, t, RotationPath::Long), slerpTextbook(a, b, t), 1e-14);
        ++compared;
    }
    EXPECT_GT(compared, 1500);
}

TEST(Slerp, TextbookFormulaIsUndefinedForEqualKeys) {
    // phi = acos(1) = 0: 0/0.
    EXPECT_TRUE(std::isnan(slerpTextbook(Quaternion{}, Quaternion{}, 0.5).w));
    // ...while the robust one is fine there.
    expectNear(slerp(Quaternion{}, Quaternion{}, 0.5), Quaternion{}, 0);
}

TEST(Slerp, IdenticalKeysStayPut) {
    Random random(47);
    for (int n = 0; n < 200; ++n) {
        const Quaternion q = random.rotation();
        for (const double t : {-1.0, 0.0, 0.3, 0.5, 1.0, 2.0}) expectNear(slerp(q, q, t), q, 2.3e-16);
    }
}

TEST(Slerp, AntipodalKeysAreOneRotationAndStayPut) {
    Random random(48);
    for (int n = 0; n < 200; ++n) {
        const Quaternion q = random.rotation();
        for (const double t : {0.0, 0.25, 0.5, 1.0}) expectNear(slerp(q, -q, t), q, 2.3e-16);
    }
}

TEST(Slerp, LongPathCoversTwoPiMinusTheShortest) {
    Random random(49);
    for (int n = 0; n < 300; ++n) {
        const Quaternion a = random.rotation(), b = random.rotation();
        const double shortest = angularDistance(a, b);
        double walked = 0;
        Quaternion previous = a;
        for (int step = 1; step <= 200; ++step) {
            const Quaternion next = slerp(a, b, step / 200.0, RotationPath::Long);
            walked += angularDistance(previous, next);
            previous = next;
        }
        EXPECT_NEAR(walked, 2 * kPi - shortest, 1e-11);
        expectNearUpToSign(previous, b, 1e-15);  // and it does arrive at b
    }
}

TEST(Slerp, LongPathBetweenEqualRotationsIsAFullTurnAboutTheLocalX) {
    const Quaternion q = normalize(Quaternion{0.2, -0.4, 0.1, 0.9});
    for (const double t : {0.0, 0.25, 0.5, 0.75, 1.0}) {
        const Quaternion expected = q * Quaternion{std::sin(kPi * t), 0, 0, std::cos(kPi * t)};
        expectNear(slerp(q, q, t, RotationPath::Long), expected, 1e-15);
        expectNear(slerp(q, -q, t, RotationPath::Long), expected, 1e-15);
    }
}

TEST(Slerp, KeysAHalfTurnApartWithDotZero) {
    // The identity and the half turn about x: dot 0, both arcs are half turns.
    const Quaternion a = Quaternion::identity(), b{1, 0, 0, 0};
    for (const double t : {0.0, 0.1, 0.5, 0.9, 1.0}) {
        expectNear(slerp(a, b, t), {std::sin(t * kPi / 2), 0, 0, std::cos(t * kPi / 2)}, 2.3e-16);
        EXPECT_NEAR(angularDistance(a, slerp(a, b, t)), t * kPi, 1e-15);
    }
    Random random(50);
    for (int n = 0; n < 500; ++n) {
        const Quaternion q = random.rotation();
        const Quaternion halfTurn = q * Quaternion::pure(random.direction());  // dot(q, .) = 0
        for (const double t : {0.2, 0.6, 1.0}) {
            EXPECT_NEAR(angularDistance(q, slerp(q, halfTurn, t)), t * kPi, 1e-14);
            EXPECT_NEAR(angularDistance(q, slerp(q, halfTurn, t, RotationPath::Long)), t * kPi, 1e-14);
        }
    }
}

TEST(Slerp, NormalizesItsInputs) {
    Random random(51);
    for (int n = 0; n < 500; ++n) {
        const Quaternion a = random.rotation(), b = random.rotation();
        const double t = random.uniform();
        expectNear(slerp(random.uniform(0.01, 100) * a, random.uniform(0.01, 100) * b, t), slerp(a, b, t), 1e-15);
    }
}

TEST(Slerp, RejectsZeroAndNonFiniteKeysAndParameters) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    expectMathError([] { slerp(Quaternion{0, 0, 0, 0}, Quaternion{}, 0.5); }, "slerp: first key", "zero length");
    expectMathError([&] { slerp(Quaternion{}, Quaternion{nan, 0, 0, 1}, 0.5); }, "slerp: second key", "nan");
    expectMathError([&] { slerp(Quaternion{}, Quaternion{}, nan); }, "slerp", "interpolation parameter", "nan");
    expectMathError([&] { nlerp(Quaternion{}, Quaternion{0, 0, 0, 0}, 0.5); }, "nlerp: second key");
    expectMathError([&] { nlerp(Quaternion{}, Quaternion{}, std::numeric_limits<double>::infinity()); }, "nlerp");
}

// --- nlerp ---

TEST(Nlerp, FollowsTheShortArcButNotAtConstantSpeed) {
    Random random(52);
    for (int n = 0; n < 500; ++n) {
        const Quaternion a = random.rotation(), b = random.rotation();  // about half with a . b < 0
        const double whole = angularDistance(a, b);
        for (const double t : {0.1, 0.3, 0.5, 0.8}) {
            const Quaternion q = nlerp(a, b, t);
            EXPECT_NEAR(length(q), 1.0, kUnit);
            // On the short arc: no detour.
            EXPECT_NEAR(angularDistance(a, q) + angularDistance(q, b), whole, 1e-12);
        }
        // Symmetric, so it agrees with slerp half way, and nowhere else in general.
        expectNearUpToSign(nlerp(a, b, 0.5), slerp(a, b, 0.5), 1e-15);
    }
    const Quaternion a = Quaternion::identity(), b = quaternionFromAxisAngle({0, 1, 0}, 2.5);
    EXPECT_GT(angularDistance(nlerp(a, b, 0.25), slerp(a, b, 0.25)), 0.05);
}

// --- squad ---

std::vector<Quaternion> wanderingKeys(Random& random, int count) {
    std::vector<Quaternion> keys{random.rotation()};
    for (int i = 1; i < count; ++i) keys.push_back(turnedBy(random, keys.back(), random.uniform(0.2, 1.5)));
    return keys;
}

TEST(Squad, PassesThroughItsKeys) {
    Random random(61);
    for (int n = 0; n < 50; ++n) {
        std::vector<Quaternion> keys = wanderingKeys(random, 6);
        keys[3] = -keys[3];  // the sign of a key is no matter
        const SquadKeys spline = squadControlPoints(keys);
        ASSERT_EQ(spline.keys.size(), keys.size());
        ASSERT_EQ(spline.controls.size(), keys.size());
        for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
            expectNear(squad(spline, i, 0.0), spline.keys[i], 1e-15);
            expectNear(squad(spline, i, 1.0), spline.keys[i + 1], 1e-15);
            expectNearUpToSign(spline.keys[i], keys[i], 1e-15);
            EXPECT_GE(dot(spline.keys[i], spline.keys[i + 1]), 0.0);
        }
    }
}

TEST(Squad, IsContinuousWithAContinuousTangentAtInnerKeys) {
    Random random(62);
    const double h = 1e-5;
    // Second-order one-sided differences: error O(h^2) plus rounding 1e-16 / h.
    const auto derivativeAtStart = [&](const SquadKeys& s, std::size_t seg) {
        return (-3.0 * squad(s, seg, 0) + 4.0 * squad(s, seg, h) - squad(s, seg, 2 * h)) / (2 * h);
    };
    const auto derivativeAtEnd = [&](const SquadKeys& s, std::size_t seg) {
        return (3.0 * squad(s, seg, 1) - 4.0 * squad(s, seg, 1 - h) + squad(s, seg, 1 - 2 * h)) / (2 * h);
    };
    for (int n = 0; n < 50; ++n) {
        const SquadKeys spline = squadControlPoints(wanderingKeys(random, 5));
        for (std::size_t i = 1; i + 1 < spline.keys.size(); ++i) {
            expectNear(squad(spline, i - 1, 1.0), squad(spline, i, 0.0), 1e-15);
            expectNear(derivativeAtEnd(spline, i - 1), derivativeAtStart(spline, i), 1e-7);
        }
    }
    // The check has teeth: with the keys as their own control points (plain slerp), the tangent
    // jumps at every key.
    const SquadKeys spline = squadControlPoints(wanderingKeys(random, 3));
    SquadKeys noTangents = spline;
    noTangents.controls = spline.keys;
    const Quaternion jump = derivativeAtEnd(noTangents, 0) - derivativeAtStart(noTangents, 1);
    EXPECT_GT(length(jump), 1e-3);
}

TEST(Squad, ControlPointsFollowShoemakeWithDuplicatedEndKeys) {
    Random random(63);
    const std::vector<Quaternion> keys = wanderingKeys(random, 4);
    const SquadKeys spline = squadControlPoints(keys);
    const std::vector<Quaternion>& q = spline.keys;
    const auto control = [](const Quaternion& prev, const Quaternion& key, const Quaternion& next) {
        const Quaternion sum = log(inverse(key) * next) + log(inverse(key) * prev);
        return key * exp(-0.25 * sum);
    };
    expectNear(spline.controls[0], control(q[0], q[0], q[1]), 1e-15);
    expectNear(spline.controls[1], control(q[0], q[1], q[2]), 1e-15);
    expectNear(spline.controls[2], control(q[1], q[2], q[3]), 1e-15);
    expectNear(spline.controls[3], control(q[2], q[3], q[3]), 1e-15);
}

TEST(Squad, KeysEvenlySpacedOnOneArcGiveSlerp) {
    // q_i = q_0 r^i: the two logs cancel, s_i = q_i, and squad reduces to slerp.
    Random random(64);
    const Quaternion q0 = random.rotation(), r = quaternionFromAxisAngle(random.direction(), 0.7);
    std::vector<Quaternion> keys{q0};
    for (int i = 1; i < 5; ++i) keys.push_back(keys.back() * r);
    const SquadKeys spline = squadControlPoints(keys);
    for (std::size_t i = 1; i + 1 < keys.size(); ++i) expectNear(spline.controls[i], spline.keys[i], 1e-15);
    for (const double t : {0.1, 0.5, 0.9})
        expectNear(squad(spline, 2, t), slerp(spline.keys[2], spline.keys[3], t), 1e-15);
}

TEST(Squad, HandlesOneAndTwoKeys) {
    const Quaternion a = normalize(Quaternion{1, 2, 3, 4}), b = normalize(Quaternion{-1, 0, 2, 5});
    const SquadKeys single = squadControlPoints(std::vector<Quaternion>{2.0 * a});
    expectNear(squad(single, 0, 0.4), a, 2.3e-16);
    const SquadKeys pair = squadControlPoints(std::vector<Quaternion>{a, b});
    expectNear(squad(pair, 0, 0.0), a, 1e-15);
    expectNear(squad(pair, 0, 1.0), b, 1e-15);
    EXPECT_NEAR(length(squad(pair, 0, 0.5)), 1.0, kUnit);
}

TEST(Squad, RejectsNoKeysBadKeysAndMissingSegments) {
    expectMathError([] { squadControlPoints({}); }, "squadControlPoints", "at least one key");
    const std::vector<Quaternion> withZero{Quaternion{}, Quaternion{}, Quaternion{0, 0, 0, 0}};
    expectMathError([&] { squadControlPoints(withZero); }, "squadControlPoints: key 2", "zero length");
    const SquadKeys spline = squadControlPoints(std::vector<Quaternion>{Quaternion{}, Quaternion{1, 0, 0, 1}});
    expectMathError([&] { squad(spline, 1, 0.5); }, "segment 1", "2 keys");
    expectMathError([&] { squad(spline, 0, std::numeric_limits<double>::quiet_NaN()); }, "squad",
                    "interpolation parameter");
}

}  // namespace
}  // namespace versor
