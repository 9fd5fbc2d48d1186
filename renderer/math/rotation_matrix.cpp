// Matrix to quaternion: checking that a matrix is a rotation, and Shepperd's method.
#include "renderer/math/rotation_matrix.h"

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "renderer/core/error.h"

namespace versor {
namespace {

constexpr const char* kContext = "quaternionFromMatrix: not a rotation matrix";

std::string format(const Mat3& m) {
    return fmt::format("[[{}, {}, {}], [{}, {}, {}], [{}, {}, {}]]", m.m[0][0], m.m[0][1], m.m[0][2], m.m[1][0],
                       m.m[1][1], m.m[1][2], m.m[2][0], m.m[2][1], m.m[2][2]);
}

[[noreturn]] void reject(const Mat3& m, const std::string& reason) {
    throw MathError(fmt::format("{}: {}; the matrix is {}", kContext, reason, format(m)));
}

void requireTolerance(double tolerance) {
    if (!(tolerance >= 0) || !std::isfinite(tolerance))
        throw MathError(fmt::format("quaternionFromMatrix: expected a finite tolerance >= 0, found {}", tolerance));
}

// Rejects, with the reason, a matrix that is not a rotation within `tolerance`: the entries of
// M^T M - I are the squared column lengths minus 1 (scale) and the columns' dot products
// (shear); an orthonormal matrix with determinant -1 is a mirror.
void requireRotation(const Mat3& m, double tolerance) {
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            if (!std::isfinite(m.m[r][c])) reject(m, fmt::format("entry ({}, {}) is {}", r, c, m.m[r][c]));
    for (int c = 0; c < 3; ++c) {
        const double n2 = lengthSquared(m.column(c));
        if (std::abs(n2 - 1.0) > tolerance)
            reject(m, fmt::format("column {} has length {} (squared length off 1 by {}, tolerance {}): it is scaled", c,
                                  std::sqrt(n2), n2 - 1.0, tolerance));
    }
    for (int a = 0; a < 3; ++a)
        for (int b = a + 1; b < 3; ++b) {
            const double d = dot(m.column(a), m.column(b));
            if (std::abs(d) > tolerance)
                reject(m, fmt::format("columns {} and {} have dot product {} (tolerance {}): it is sheared, "
                                      "its columns are not orthogonal",
                                      a, b, d, tolerance));
        }
    const double det = determinant(m);
    if (det < 0) reject(m, fmt::format("its determinant is {} (expected +1): it is a mirror (a reflection)", det));
}

// Shepperd (1978): 4w^2 = 1 + trace, 4x^2 = 1 + 2 m00 - trace, and so on; the largest of the
// four is >= 1/4, so taking its square root and dividing the off-diagonal sums and differences
// by it never loses precision.
Quaternion shepperd(const Mat3& m) {
    const auto& a = m.m;
    const double trace = a[0][0] + a[1][1] + a[2][2];
    Quaternion q;
    if (trace >= a[0][0] && trace >= a[1][1] && trace >= a[2][2]) {
        const double r = std::sqrt(1.0 + trace);  // 2 |w|
        const double s = 0.5 / r;
        q = {(a[2][1] - a[1][2]) * s, (a[0][2] - a[2][0]) * s, (a[1][0] - a[0][1]) * s, 0.5 * r};
    } else if (a[0][0] >= a[1][1] && a[0][0] >= a[2][2]) {
        const double r = std::sqrt(1.0 + (a[0][0] - a[1][1] - a[2][2]));  // 2 |x|
        const double s = 0.5 / r;
        q = {0.5 * r, (a[0][1] + a[1][0]) * s, (a[0][2] + a[2][0]) * s, (a[2][1] - a[1][2]) * s};
    } else if (a[1][1] >= a[2][2]) {
        const double r = std::sqrt(1.0 + (a[1][1] - a[0][0] - a[2][2]));  // 2 |y|
        const double s = 0.5 / r;
        q = {(a[0][1] + a[1][0]) * s, 0.5 * r, (a[1][2] + a[2][1]) * s, (a[0][2] - a[2][0]) * s};
    } else {
        const double r = std::sqrt(1.0 + (a[2][2] - a[0][0] - a[1][1]));  // 2 |z|
        const double s = 0.5 / r;
        q = {(a[0][2] + a[2][0]) * s, (a[1][2] + a[2][1]) * s, 0.5 * r, (a[1][0] - a[0][1]) * s};
    }
    // One rotation, two quaternions: return the one with w >= 0, and exactly unit even when
    // the matrix was only orthonormal within the tolerance.
    return normalize(q.w < 0 ? -q : q);
}

}  // namespace

Quaternion quaternionFromMatrix(const Mat3& m, double tolerance) {
    requireTolerance(tolerance);
    requireRotation(m, tolerance);
    return shepperd(m);
}

Quaternion quaternionFromMatrix(const Mat4& m, double tolerance) {
    requireTolerance(tolerance);
    const auto& a = m.m;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            if (!std::isfinite(a[r][c]))
                throw MathError(fmt::format("{}: entry ({}, {}) of the 4x4 matrix is {}", kContext, r, c, a[r][c]));
    const Vec3 t = m.translation();
    if (std::abs(t.x) > tolerance || std::abs(t.y) > tolerance || std::abs(t.z) > tolerance)
        throw MathError(
            fmt::format("{}: it translates by ({}, {}, {}) (tolerance {})", kContext, t.x, t.y, t.z, tolerance));
    if (std::abs(a[3][0]) > tolerance || std::abs(a[3][1]) > tolerance || std::abs(a[3][2]) > tolerance ||
        std::abs(a[3][3] - 1.0) > tolerance)
        throw MathError(fmt::format("{}: its bottom row is ({}, {}, {}, {}) (expected (0, 0, 0, 1), tolerance {})",
                                    kContext, a[3][0], a[3][1], a[3][2], a[3][3], tolerance));
    return quaternionFromMatrix(m.linear(), tolerance);
}

}  // namespace versor
