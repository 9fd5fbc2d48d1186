// 4x4 affine transforms for column vectors (p' = M * p; M * N applies N first), stored
// row-major: m[row][col]. The bottom row of every matrix built here is (0, 0, 0, 1).
#pragma once

#include <array>

#include "renderer/math/mat3.h"
#include "renderer/math/vec3.h"

namespace versor {

struct Mat4 {
    std::array<std::array<double, 4>, 4> m{};

    static constexpr Mat4 identity() { return Mat4{{{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}}}; }
    /// The affine transform p -> linear * p + translation.
    static constexpr Mat4 affine(const Mat3& linear, const Vec3& translation) {
        Mat4 r = identity();
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) r.m[i][j] = linear.m[i][j];
        r.m[0][3] = translation.x;
        r.m[1][3] = translation.y;
        r.m[2][3] = translation.z;
        return r;
    }

    constexpr double operator()(int row, int col) const { return m[row][col]; }
    constexpr double& operator()(int row, int col) { return m[row][col]; }
    constexpr Mat3 linear() const {
        return Mat3{{{{m[0][0], m[0][1], m[0][2]}, {m[1][0], m[1][1], m[1][2]}, {m[2][0], m[2][1], m[2][2]}}}};
    }
    constexpr Vec3 translation() const { return {m[0][3], m[1][3], m[2][3]}; }

    friend constexpr bool operator==(const Mat4&, const Mat4&) = default;
};

constexpr Mat4 operator*(const Mat4& a, const Mat4& b) {
    Mat4 r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            r.m[i][j] = a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j] + a.m[i][2] * b.m[2][j] + a.m[i][3] * b.m[3][j];
    return r;
}

/// Transforms a point (w = 1): rotated, scaled and translated.
constexpr Vec3 transformPoint(const Mat4& a, const Vec3& p) { return a.linear() * p + a.translation(); }

/// Transforms a direction (w = 0): rotated and scaled, never translated.
constexpr Vec3 transformVector(const Mat4& a, const Vec3& v) { return a.linear() * v; }

/// Inverse of an affine transform; the caller guarantees its linear part is invertible.
constexpr Mat4 inverseAffine(const Mat4& a) {
    const Mat3 invLinear = inverse(a.linear());
    return Mat4::affine(invLinear, -(invLinear * a.translation()));
}

}  // namespace versor
