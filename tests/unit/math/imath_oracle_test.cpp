// The rotation library checked against an independent implementation, Imath's Quat, on the
// same seeded random inputs. Imath stores (r, v) = (w, (x, y, z)) and its matrices are for row
// vectors (v' = v * M), the transpose of ours.
#include <Imath/ImathMatrix.h>
#include <Imath/ImathQuat.h>
#include <Imath/ImathVec.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "renderer/math/quaternion.h"
#include "renderer/math/quaternion_interpolation.h"
#include "renderer/math/rotation_matrix.h"
#include "tests/unit/math/rotation_test_support.h"

namespace versor {
namespace {

using rotation_test::expectNear;
using rotation_test::Random;

Imath::Quatd toImath(const Quaternion& q) { return {q.w, q.x, q.y, q.z}; }
Quaternion fromImath(const Imath::Quatd& q) { return {q.v.x, q.v.y, q.v.z, q.r}; }
Imath::V3d toImath(const Vec3& v) { return {v.x, v.y, v.z}; }
Vec3 fromImath(const Imath::V3d& v) { return {v.x, v.y, v.z}; }

constexpr int kSamples = 2000;

TEST(QuaternionVsImath, Product) {
    Random random(71);
    for (int n = 0; n < kSamples; ++n) {
        const Quaternion a{random.vector(2), random.uniform(-2, 2)}, b{random.vector(2), random.uniform(-2, 2)};
        expectNear(a * b, fromImath(toImath(a) * toImath(b)), 1e-15);
    }
}

TEST(QuaternionVsImath, ConjugateInverseAndNormalize) {
    Random random(72);
    for (int n = 0; n < kSamples; ++n) {
        const Quaternion q{random.vector(3), random.uniform(-3, 3)};
        EXPECT_EQ(conjugate(q), fromImath(~toImath(q)));
        expectNear(inverse(q), fromImath(toImath(q).inverse()), 1e-15);
        expectNear(normalize(q), fromImath(toImath(q).normalized()), 2.3e-16);
        EXPECT_NEAR(length(q), toImath(q).length(), 1e-15);
        EXPECT_NEAR(dot(q, q), toImath(q) ^ toImath(q), 1e-14);
    }
}

TEST(QuaternionVsImath, RotateVector) {
    Random random(73);
    for (int n = 0; n < kSamples; ++n) {
        const Quaternion q = random.rotation();
        const Vec3 v = random.vector(3);
        const Imath::Quatd iq = toImath(q);
        expectNear(rotate(q, v), fromImath(iq.rotateVector(toImath(v))), 1e-14);
        expectNear(rotate(q, v), fromImath(toImath(v) * iq), 1e-14);  // Imath's fast form
        expectNear(rotateBySandwich(q, v), fromImath(iq.rotateVector(toImath(v))), 1e-14);
    }
}

TEST(QuaternionVsImath, ToMatrixIsTheTransposeOfImaths) {
    Random random(74);
    for (int n = 0; n < kSamples; ++n) {
        const Quaternion q = random.rotation();
        const Mat3 m = toMat3(q);
        const Imath::M33d im = toImath(q).toMatrix33();
        const Imath::M44d im4 = toImath(q).toMatrix44();
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) {
                EXPECT_NEAR(m(r, c), im[c][r], 1e-15);
                EXPECT_NEAR(toMat4(q)(r, c), im4[c][r], 1e-15);
            }
        // Column vector M * v against Imath's row vector v * M.
        const Vec3 v = random.vector();
        expectNear(m * v, fromImath(toImath(v) * im), 1e-15);
    }
}

TEST(QuaternionVsImath, AxisAngle) {
    Random random(75);
    for (int n = 0; n < kSamples; ++n) {
        const Vec3 axis = random.direction() * random.uniform(0.1, 10);
        const double angle = random.uniform(-7, 7);
        Imath::Quatd iq;
        iq.setAxisAngle(toImath(axis), angle);
        expectNear(quaternionFromAxisAngle(axis, angle), fromImath(iq), 1e-15);
        // Imath's angle() is in [0, 2 pi]; on the w >= 0 representative it is ours, in [0, pi].
        Quaternion q = random.rotation();
        if (q.w < 0) q = -q;
        const AxisAngle ours = toAxisAngle(q);
        EXPECT_NEAR(ours.radians, toImath(q).angle(), 1e-15);
        expectNear(ours.axis, fromImath(toImath(q).axis()), 1e-14);
    }
}

TEST(QuaternionVsImath, LogAndExp) {
    Random random(76);
    for (int n = 0; n < kSamples; ++n) {
        const Quaternion q = random.rotation();
        // Imath's log takes acos(w), which loses digits near w = +-1: compare away from there.
        if (std::abs(q.w) > 0.999) continue;
        const Quaternion ours = log(q), theirs = fromImath(toImath(q).log());
        expectNear(ours.vectorPart(), theirs.vectorPart(), 1e-14);
        EXPECT_NEAR(ours.w, theirs.w, 2.3e-16);
        const Quaternion pure = Quaternion::pure(random.vector(3));
        expectNear(exp(pure), fromImath(toImath(pure).exp()), 1e-15);
    }
}

TEST(QuaternionVsImath, SlerpShortestArcAndSlerpAsGiven) {
    Random random(77);
    for (int n = 0; n < kSamples; ++n) {
        const Quaternion a = random.rotation(), b = random.rotation();
        const double t = random.uniform();
        expectNear(slerp(a, b, t), fromImath(Imath::slerpShortestArc(toImath(a), toImath(b), t)), 1e-15);
        // Imath's slerp never flips: our shortest path for a positive dot, our long one for a
        // negative dot (away from -1, where its coefficients cancel).
        const double d = dot(a, b);
        if (d < -0.9) continue;
        const RotationPath path = d >= 0 ? RotationPath::Shortest : RotationPath::Long;
        expectNear(slerp(a, b, t, path), fromImath(Imath::slerp(toImath(a), toImath(b), t)), 1e-14);
    }
}

TEST(QuaternionVsImath, AngleBetween) {
    Random random(78);
    for (int n = 0; n < kSamples; ++n) {
        const Quaternion a = random.rotation(), b = random.rotation();
        // Imath's angle4D is the angle between the 4D vectors; the rotation angle is twice that
        // of the nearer of b and -b.
        const Quaternion nearB = dot(a, b) < 0 ? -b : b;
        EXPECT_NEAR(angularDistance(a, b), 2 * Imath::angle4D(toImath(a), toImath(nearB)), 1e-14);
    }
}

TEST(QuaternionVsImath, SquadControlPointsAndCurve) {
    Random random(79);
    for (int n = 0; n < 100; ++n) {
        std::vector<Quaternion> keys{random.rotation()};
        for (int i = 1; i < 5; ++i)
            keys.push_back(keys.back() * quaternionFromAxisAngle(random.direction(), random.uniform(0.2, 1.5)));
        const SquadKeys spline = squadControlPoints(keys);
        const std::vector<Quaternion>& q = spline.keys;
        for (std::size_t i = 1; i + 1 < q.size(); ++i) {
            const Imath::Quatd s = Imath::intermediate(toImath(q[i - 1]), toImath(q[i]), toImath(q[i + 1]));
            expectNear(spline.controls[i], fromImath(s), 1e-14);
        }
        for (std::size_t i = 1; i + 2 < q.size(); ++i) {
            const double t = random.uniform();
            const Imath::Quatd theirs = Imath::squad(toImath(q[i]), toImath(spline.controls[i]),
                                                     toImath(spline.controls[i + 1]), toImath(q[i + 1]), t);
            expectNear(squad(spline, i, t), fromImath(theirs), 1e-14);
        }
    }
}

}  // namespace
}  // namespace versor
