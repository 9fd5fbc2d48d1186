// Rotation matrices and quaternions, both ways. Matrices are for column vectors (p' = M * p,
// see mat3.h); the conventions of the rotation library are stated in quaternion.h.
#pragma once

#include "renderer/math/mat3.h"
#include "renderer/math/mat4.h"
#include "renderer/math/quaternion.h"

namespace versor {

/// How far quaternionFromMatrix lets a matrix be from a rotation: the largest accepted
/// |(M^T M - I)_ij|, i.e. |squared column length - 1| and |dot product of two columns|. 1e-6
/// accepts a rotation written out with single-precision digits and rejects any visible scale
/// or shear.
inline constexpr double kRotationMatrixTolerance = 1e-6;

/// The rotation matrix of the unit quaternion q for column vectors:
///     | 1 - 2(y^2 + z^2)   2(xy - wz)         2(xz + wy)       |
///     | 2(xy + wz)         1 - 2(x^2 + z^2)   2(yz - wx)       |
///     | 2(xz - wy)         2(yz + wx)         1 - 2(x^2 + y^2) |
/// This is the TRANSPOSE of the matrix in the course notes (and of Imath's toMatrix33), which
/// are written for row vectors (p' = p M). q must be unit (normalize() first); not checked.
inline Mat3 toMat3(const Quaternion& q) {
    // Doubling one factor is exact, so each entry is rounded as in the formula above.
    const double x2 = q.x + q.x, y2 = q.y + q.y, z2 = q.z + q.z;
    const double xx = q.x * x2, yy = q.y * y2, zz = q.z * z2;
    const double xy = q.x * y2, xz = q.x * z2, yz = q.y * z2;
    const double wx = q.w * x2, wy = q.w * y2, wz = q.w * z2;
    return Mat3{{{{1.0 - (yy + zz), xy - wz, xz + wy},
                  {xy + wz, 1.0 - (xx + zz), yz - wx},
                  {xz - wy, yz + wx, 1.0 - (xx + yy)}}}};
}

/// toMat3(q) as a 4x4 transform with no translation. q must be unit; not checked.
inline Mat4 toMat4(const Quaternion& q) { return Mat4::affine(toMat3(q), Vec3{}); }

/// The unit quaternion, with w >= 0, of a rotation matrix (column vectors), by Shepperd's
/// method: it solves for the largest of |w|, |x|, |y|, |z| first (branching on the largest of
/// the trace and the diagonal), so it stays accurate for every trace, including half turns
/// (trace -1). A matrix that is not a rotation within `tolerance` (see
/// kRotationMatrixTolerance) is a MathError that says why: a non-finite entry, a scaled column,
/// sheared (non-orthogonal) columns, or a mirror (determinant -1), with the amounts found.
Quaternion quaternionFromMatrix(const Mat3& m, double tolerance = kRotationMatrixTolerance);

/// As above for a 4x4 matrix, which must moreover have no translation and a bottom row of
/// (0, 0, 0, 1), each within `tolerance`.
Quaternion quaternionFromMatrix(const Mat4& m, double tolerance = kRotationMatrixTolerance);

}  // namespace versor
