#include "renderer/math/rotation_matrix.h"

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
// A few ulps of 1 for each of two rounded matrix computations (see IsOrthonormal...).
constexpr double kMatrixRounding = 2.5e-15;

void expectNear(const Mat3& a, const Mat3& b, double tolerance) {
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(a(r, c), b(r, c), tolerance) << "entry (" << r << ", " << c << ")";
}

// The course notes' matrix, typed in as printed there (it is written for row vectors, p' = p R).
Mat3 lectureMatrix(const Quaternion& q) {
    const double x = q.x, y = q.y, z = q.z, w = q.w;
    return Mat3{{{{1 - 2 * y * y - 2 * z * z, 2 * x * y + 2 * w * z, 2 * x * z - 2 * w * y},
                  {2 * x * y - 2 * w * z, 1 - 2 * x * x - 2 * z * z, 2 * y * z + 2 * w * x},
                  {2 * x * z + 2 * w * y, 2 * y * z - 2 * w * x, 1 - 2 * x * x - 2 * y * y}}}};
}

Vec3 rowVectorTimes(const Vec3& p, const Mat3& m) { return transpose(m) * p; }

Mat3 scaled(const Mat3& m, double s) {
    Mat3 r = m;
    for (auto& row : r.m)
        for (double& v : row) v *= s;
    return r;
}

TEST(RotationMatrix, IsTheTransposeOfTheLectureMatrix) {
    Random random(21);
    for (int n = 0; n < 1000; ++n) {
        const Quaternion q = random.rotation();
        // The notes' matrix is for row vectors; ours is for column vectors: one is the
        // transpose of the other, and both rotate p the same way.
        expectNear(toMat3(q), transpose(lectureMatrix(q)), 1e-15);
        const Vec3 p = random.vector(2);
        expectNear(rowVectorTimes(p, lectureMatrix(q)), toMat3(q) * p, 1e-15);
    }
}

TEST(RotationMatrix, AgreesWithTheSandwich) {
    Random random(22);
    for (int n = 0; n < 5000; ++n) {
        const Quaternion q = random.rotation();
        const Vec3 p = random.vector(3);
        expectNear(toMat3(q) * p, rotateBySandwich(q, p), 1e-14);
    }
}

TEST(RotationMatrix, IsOrthonormalWithDeterminantOne) {
    Random random(23);
    for (int n = 0; n < 1000; ++n) {
        const Mat3 m = toMat3(random.rotation());
        // Each entry of toMat3 carries a few ulps of rounding and M^T M adds a few more: the
        // largest error measured over 200000 rotations is 8 eps = 1.8e-15.
        expectNear(transpose(m) * m, Mat3::identity(), kMatrixRounding);
        EXPECT_NEAR(determinant(m), 1.0, kMatrixRounding);
    }
}

TEST(RotationMatrix, ProductOfQuaternionsIsProductOfMatrices) {
    Random random(24);
    for (int n = 0; n < 1000; ++n) {
        const Quaternion a = random.rotation(), b = random.rotation();
        // b first, then a, on both sides.
        expectNear(toMat3(a * b), toMat3(a) * toMat3(b), 1e-15);
    }
}

TEST(RotationMatrix, Mat4IsTheRotationWithoutTranslation) {
    Random random(25);
    for (int n = 0; n < 200; ++n) {
        const Quaternion q = random.rotation();
        const Mat4 m = toMat4(q);
        EXPECT_EQ(m.linear(), toMat3(q));
        EXPECT_EQ(m.translation(), Vec3());
        EXPECT_EQ(m(3, 0), 0.0);
        EXPECT_EQ(m(3, 3), 1.0);
        const Vec3 p = random.vector();
        expectNear(transformPoint(m, p), rotate(q, p), 1e-15);
        expectNear(quaternionFromMatrix(m), q.w < 0 ? -q : q, 1e-15);
    }
}

TEST(RotationMatrix, FromMatrixInvertsToMatrixUpToSign) {
    Random random(26);
    for (int n = 0; n < 5000; ++n) {
        const Quaternion q = random.rotation();
        const Quaternion back = quaternionFromMatrix(toMat3(q));
        EXPECT_GE(back.w, 0.0);
        expectNearUpToSign(back, q, 1e-15);
        EXPECT_NEAR(length(back), 1.0, 2.3e-16);
    }
}

TEST(RotationMatrix, FromMatrixIsAccurateInEveryShepperdBranch) {
    // One rotation per largest component: w (small angle), then x, y, z (near half turns).
    for (const Quaternion& q : {normalize(Quaternion{0.1, 0.2, 0.3, 0.9}), normalize(Quaternion{0.9, 0.2, -0.3, 0.1}),
                                normalize(Quaternion{0.2, -0.9, 0.3, 0.1}), normalize(Quaternion{-0.3, 0.2, 0.9, 0.1})})
        expectNearUpToSign(quaternionFromMatrix(toMat3(q)), q, 1e-15);
}

TEST(RotationMatrix, FromMatrixHandlesHalfTurnsWhereTheTraceIsMinusOne) {
    // About each axis: exact.
    EXPECT_EQ(quaternionFromMatrix(Mat3{{{{1, 0, 0}, {0, -1, 0}, {0, 0, -1}}}}), Quaternion(1, 0, 0, 0));
    EXPECT_EQ(quaternionFromMatrix(Mat3{{{{-1, 0, 0}, {0, 1, 0}, {0, 0, -1}}}}), Quaternion(0, 1, 0, 0));
    EXPECT_EQ(quaternionFromMatrix(Mat3{{{{-1, 0, 0}, {0, -1, 0}, {0, 0, 1}}}}), Quaternion(0, 0, 1, 0));
    Random random(27);
    for (int n = 0; n < 2000; ++n) {
        const Vec3 axis = random.direction();
        // Exactly a half turn, and within 1e-7 rad of one (trace within ~1e-14 of -1).
        for (const double angle : {kPi, kPi - 1e-7, kPi - random.uniform(0, 1e-3)}) {
            const Quaternion q = quaternionFromAxisAngle(axis, angle);
            const Mat3 m = toMat3(q);
            const Quaternion back = quaternionFromMatrix(m);
            expectNearUpToSign(back, q, 1e-15);
            expectNear(toMat3(back), m, kMatrixRounding);
        }
    }
}

TEST(RotationMatrix, RejectsAMirror) {
    const Mat3 mirror{{{{1, 0, 0}, {0, 1, 0}, {0, 0, -1}}}};
    expectMathError([&] { quaternionFromMatrix(mirror); }, "quaternionFromMatrix", "not a rotation", "mirror",
                    "determinant is -1");
    // A rotation composed with a reflection is still a mirror.
    const Mat3 rotatedMirror = toMat3(normalize(Quaternion{1, 2, 3, 4})) * scaled(Mat3::identity(), -1);
    expectMathError([&] { quaternionFromMatrix(rotatedMirror); }, "mirror");
}

TEST(RotationMatrix, RejectsAScaledMatrix) {
    const Mat3 m = scaled(toMat3(normalize(Quaternion{1, -2, 3, 1})), 2);
    expectMathError([&] { quaternionFromMatrix(m); }, "not a rotation", "column 0 has length 2", "scaled");
    Mat3 oneAxis = Mat3::identity();
    oneAxis(1, 1) = 1.01;
    expectMathError([&] { quaternionFromMatrix(oneAxis); }, "column 1 has length 1.01", "scaled");
}

TEST(RotationMatrix, RejectsAShearedMatrix) {
    Mat3 shear = Mat3::identity();
    shear(0, 1) = 0.5;  // x' = x + 0.5 y: column 1 = (0.5, 1, 0)
    // The sheared column is also longer; a pure shear check uses unit columns at 60 degrees.
    const Mat3 unitColumns = Mat3::fromColumns({1, 0, 0}, {0.5, std::sqrt(0.75), 0}, {0, 0, 1});
    expectMathError([&] { quaternionFromMatrix(unitColumns); }, "columns 0 and 1", "dot product 0.5", "sheared");
    expectMathError([&] { quaternionFromMatrix(shear); }, "not a rotation");
}

TEST(RotationMatrix, RejectsNonFiniteEntries) {
    Mat3 m = Mat3::identity();
    m(1, 2) = std::numeric_limits<double>::quiet_NaN();
    expectMathError([&] { quaternionFromMatrix(m); }, "not a rotation", "entry (1, 2) is nan");
    m(1, 2) = std::numeric_limits<double>::infinity();
    expectMathError([&] { quaternionFromMatrix(m); }, "entry (1, 2) is inf");
}

TEST(RotationMatrix, AcceptsSmallErrorsWithinTheTolerance) {
    const Quaternion q = normalize(Quaternion{0.3, -0.1, 0.4, 0.8});
    Mat3 m = toMat3(q);
    // As if written out with seven significant digits.
    for (auto& row : m.m)
        for (double& v : row) v = std::round(v * 1e7) / 1e7;
    const Quaternion back = quaternionFromMatrix(m);
    EXPECT_NEAR(length(back), 1.0, 2.3e-16);
    expectNearUpToSign(back, q, 1e-7);
    // The tolerance is the caller's to set.
    expectMathError([&] { quaternionFromMatrix(m, 1e-12); }, "tolerance 1e-12");
    m(0, 0) += 1e-3;
    expectMathError([&] { quaternionFromMatrix(m); }, "scaled");
    EXPECT_NO_THROW(quaternionFromMatrix(m, 1e-2));
    expectMathError([&] { quaternionFromMatrix(m, -1.0); }, "tolerance");
}

TEST(RotationMatrix, Mat4RejectsTranslationAndAProjectiveRow) {
    Mat4 m = toMat4(normalize(Quaternion{1, 2, 3, 4}));
    m(0, 3) = 2;
    expectMathError([&] { quaternionFromMatrix(m); }, "not a rotation", "translates by (2, 0, 0)");
    m(0, 3) = 0;
    m(3, 1) = 0.5;
    expectMathError([&] { quaternionFromMatrix(m); }, "bottom row is (0, 0.5, 0, 1)");
    m(3, 1) = std::numeric_limits<double>::quiet_NaN();
    expectMathError([&] { quaternionFromMatrix(m); }, "entry (3, 1) of the 4x4 matrix is nan");
}

}  // namespace
}  // namespace versor
