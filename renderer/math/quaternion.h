// Quaternions for rotations: the algebra, normalization, axis-angle, the polar form (exp, log,
// pow), rotating vectors, and the angle between two rotations. Matrices, Euler angles and
// interpolation build on this in rotation_matrix.h, euler_angles.h and
// quaternion_interpolation.h.
//
// Conventions (stated once, for every file of the rotation library):
// - Components are stored [x, y, z, w]: q = x i + y j + z k + w, scalar LAST, as in the course
//   notes and glTF. Double precision throughout; conversion to float happens only where a
//   matrix is handed to Embree.
// - Hamilton product, i*j = k (so j*k = i, k*i = j, i*i = j*j = k*k = ijk = -1).
// - Right-handed coordinates; a rotation by a positive angle about an axis turns
//   counter-clockwise when the axis points at the viewer.
// - Column vectors: a point rotates as p' = q p q^-1, its matrix as p' = M * p, and q2 * q1
//   applies q1 first (matching M2 * M1).
// - The unit quaternion (sin(phi) u, cos(phi)) rotates by 2 phi about the unit axis u; q and -q
//   are the same rotation.
// - Embree's RTCQuaternionDecomposition stores the real part first: quaternion_r = w,
//   quaternion_i = x, quaternion_j = y, quaternion_k = z.
// - Imath's Quat<T> stores r (= w) and v (= (x, y, z)) and has the same Hamilton product, but
//   its matrices are for ROW vectors (v' = v * M): Quat::toMatrix33() is the transpose of our
//   toMat3(q).
#pragma once

#include <cfloat>
#include <cmath>
#include <cstddef>
#include <iosfwd>
#include <string>
#include <string_view>

#include "renderer/math/vec3.h"

namespace versor {

/// A quaternion x i + y j + z k + w; unit quaternions stand for rotations.
struct Quaternion {
    double x = 0;  ///< coefficient of i
    double y = 0;  ///< coefficient of j
    double z = 0;  ///< coefficient of k
    double w = 1;  ///< real (scalar) part

    /// The identity rotation [0, 0, 0, 1].
    constexpr Quaternion() = default;
    /// x i + y j + z k + w, given in storage order [x, y, z, w].
    constexpr Quaternion(double x_, double y_, double z_, double w_) : x(x_), y(y_), z(z_), w(w_) {}
    /// The quaternion with vector (imaginary) part v and scalar part w.
    constexpr Quaternion(const Vec3& v, double w_) : x(v.x), y(v.y), z(v.z), w(w_) {}

    /// The identity rotation [0, 0, 0, 1].
    static constexpr Quaternion identity() { return {}; }
    /// The pure quaternion (p, 0) that stands for the point or vector p in q p q^-1.
    static constexpr Quaternion pure(const Vec3& p) { return {p, 0.0}; }

    /// The imaginary part (x, y, z).
    constexpr Vec3 vectorPart() const { return {x, y, z}; }
    /// Component i in storage order [x, y, z, w].
    constexpr double operator[](std::size_t i) const { return i == 0 ? x : i == 1 ? y : i == 2 ? z : w; }
    /// Component i in storage order [x, y, z, w].
    constexpr double& operator[](std::size_t i) { return i == 0 ? x : i == 1 ? y : i == 2 ? z : w; }

    /// -q: every component negated (the same rotation as q).
    constexpr Quaternion operator-() const { return {-x, -y, -z, -w}; }
    /// Component-wise in-place arithmetic.
    constexpr Quaternion& operator+=(const Quaternion& q) {
        x += q.x;
        y += q.y;
        z += q.z;
        w += q.w;
        return *this;
    }
    constexpr Quaternion& operator-=(const Quaternion& q) {
        x -= q.x;
        y -= q.y;
        z -= q.z;
        w -= q.w;
        return *this;
    }
    constexpr Quaternion& operator*=(double s) {
        x *= s;
        y *= s;
        z *= s;
        w *= s;
        return *this;
    }
    constexpr Quaternion& operator/=(double s) {
        x /= s;
        y /= s;
        z /= s;
        w /= s;
        return *this;
    }

    /// Exact component-wise equality (q and -q are the same rotation but not equal).
    friend constexpr bool operator==(const Quaternion&, const Quaternion&) = default;
};

/// Component-wise sum, as in the course notes: (q_v + r_v, q_w + r_w).
constexpr Quaternion operator+(Quaternion a, const Quaternion& b) { return a += b; }
/// Component-wise difference.
constexpr Quaternion operator-(Quaternion a, const Quaternion& b) { return a -= b; }
/// Every component scaled by s.
constexpr Quaternion operator*(Quaternion q, double s) { return q *= s; }
/// Every component scaled by s.
constexpr Quaternion operator*(double s, Quaternion q) { return q *= s; }
/// Every component divided by s.
constexpr Quaternion operator/(Quaternion q, double s) { return q /= s; }

/// Hamilton product: a * b = (a_w b_v + b_w a_v + a_v x b_v, a_w b_w - a_v . b_v). As a
/// rotation, a * b applies b first, then a.
constexpr Quaternion operator*(const Quaternion& a, const Quaternion& b) {
    return {a.w * b.x + a.x * b.w + (a.y * b.z - a.z * b.y), a.w * b.y + a.y * b.w + (a.z * b.x - a.x * b.z),
            a.w * b.z + a.z * b.w + (a.x * b.y - a.y * b.x), a.w * b.w - (a.x * b.x + a.y * b.y + a.z * b.z)};
}

/// The four-dimensional dot product; for unit quaternions, the cosine of half the angle
/// between the rotations (up to sign).
constexpr double dot(const Quaternion& a, const Quaternion& b) { return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w; }

/// q* = (-v, w); for a unit quaternion, the inverse rotation.
constexpr Quaternion conjugate(const Quaternion& q) { return {-q.x, -q.y, -q.z, q.w}; }

/// |q|^2 = q q* = q* q, the course notes' Norm(Q).
constexpr double lengthSquared(const Quaternion& q) { return dot(q, q); }

/// True when all four components are finite.
inline bool isFinite(const Quaternion& q) {
    return std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w);
}

/// Out-of-line careful paths of length(), normalize() and inverse(); not for direct use.
namespace detail {
double lengthWithoutOverflow(const Quaternion& q);
Quaternion normalizeCarefully(const Quaternion& q, std::string_view context);
Quaternion inverseCarefully(const Quaternion& q);
}  // namespace detail

// The inline fast paths below serve every quaternion whose squared length is a normal finite
// double; the rest (zero, non-finite, or so large or small that squaring over- or underflows)
// goes to the out-of-line careful paths, which rescale exactly by a power of two or throw.

/// |q|, without overflow or underflow for any finite q.
inline double length(const Quaternion& q) {
    const double n2 = lengthSquared(q);
    if (n2 >= DBL_MIN && n2 <= DBL_MAX) return std::sqrt(n2);
    return detail::lengthWithoutOverflow(q);
}

/// q / |q|. A zero or non-finite q is a MathError whose message starts with `context` (say,
/// "slerp: second key") and then names the quaternion found.
inline Quaternion normalize(const Quaternion& q, std::string_view context) {
    const double n2 = lengthSquared(q);
    if (n2 >= DBL_MIN && n2 <= DBL_MAX) {
        const double len = std::sqrt(n2);
        return {q.x / len, q.y / len, q.z / len, q.w / len};
    }
    return detail::normalizeCarefully(q, context);
}

/// q / |q|. A zero or non-finite q is a MathError naming the quaternion found.
inline Quaternion normalize(const Quaternion& q) { return normalize(q, "normalize"); }

/// q^-1 = q* / Norm(q), for any non-zero finite q (q * q^-1 = 1). Zero or non-finite is a
/// MathError. For a unit quaternion this equals conjugate(q), which is cheaper.
inline Quaternion inverse(const Quaternion& q) {
    const double n2 = lengthSquared(q);
    if (n2 >= DBL_MIN && n2 <= DBL_MAX) return {-q.x / n2, -q.y / n2, -q.z / n2, q.w / n2};
    return detail::inverseCarefully(q);
}

/// A rotation as an angle about a unit axis.
struct AxisAngle {
    Vec3 axis{1, 0, 0};  ///< unit length
    double radians = 0;  ///< in [0, pi] when it comes from toAxisAngle
    /// The angle in degrees.
    double degrees() const;
};

/// The rotation by `radians` about `axis` (right-handed): (sin(radians/2) u, cos(radians/2))
/// with u = axis / |axis|. A zero or non-finite axis or a non-finite angle is a MathError.
Quaternion quaternionFromAxisAngle(const Vec3& axis, double radians);

/// As quaternionFromAxisAngle with the angle in degrees; exact at multiples of 90 degrees
/// (e.g. 180 degrees about x gives exactly [1, 0, 0, 0]).
Quaternion quaternionFromAxisAngleDegrees(const Vec3& axis, double degrees);

/// The rotation q stands for (q need not be unit; q and -q give the same answer): angle in
/// [0, pi], unit axis. The identity gives axis +x and angle 0; at exactly pi either axis
/// direction is correct and the one of q's vector part is returned. Zero or non-finite q is a
/// MathError.
AxisAngle toAxisAngle(const Quaternion& q);

/// e^q = e^w (cos|v| + sin|v| v/|v|). For a pure quaternion (phi u, 0) this is the unit
/// quaternion (sin(phi) u, cos(phi)), the course notes' e^(u phi). A non-finite q, or a w so
/// large that e^w overflows, is a MathError.
Quaternion exp(const Quaternion& q);

/// The principal logarithm of a non-zero q = |q| (cos(phi) + sin(phi) u): (phi u, ln|q|) with
/// phi in [0, pi]; for unit q the result is pure. Accurate near 1 (phi from atan2, no acos)
/// and near -1 (u from the vector part, no division by sin(phi)). On the negative real axis,
/// where u is arbitrary, u = +x. Zero or non-finite q is a MathError.
Quaternion log(const Quaternion& q);

/// q^a = exp(a log q) for non-zero q: for unit q = (sin(phi) u, cos(phi)) it is
/// (sin(a phi) u, cos(a phi)), i.e. a times the rotation angle of q as stored (q and -q give
/// different powers: flip q onto w >= 0 first to scale the shorter rotation). Zero or
/// non-finite q, or a non-finite exponent, is a MathError.
Quaternion pow(const Quaternion& q, double a);

/// Rotates v by the unit quaternion q with the fast form v + 2w (u x v) + 2 u x (u x v), where
/// u = q's vector part. q must be unit (normalize() first); this is not checked.
inline Vec3 rotate(const Quaternion& q, const Vec3& v) {
    const Vec3 u{q.x, q.y, q.z};
    const Vec3 uv = cross(u, v);
    return v + 2.0 * (q.w * uv + cross(u, uv));
}

/// Rotates v literally as the course notes write it: the vector part of q (v, 0) q^-1. Any
/// non-zero q works (its length cancels); zero or non-finite q is a MathError. Slower than
/// rotate(); kept as the reference the fast form is tested against.
Vec3 rotateBySandwich(const Quaternion& q, const Vec3& v);

/// The angle in [0, pi] of the rotation that takes rotation a to rotation b (the angle of
/// a^-1 b). q and -q are distance 0 from each other. Inputs need not be unit; zero or
/// non-finite input is a MathError. Computed as 4 atan2(|a - b|, |a + b|) after normalizing
/// and choosing the sign of b with a . b >= 0, which stays accurate for nearly equal
/// rotations, where acos of a dot product near 1 loses half the digits.
double angularDistance(const Quaternion& a, const Quaternion& b);

/// "[x, y, z, w]" with every digit needed to read the same doubles back.
std::string toString(const Quaternion& q);

/// Writes toString(q) (gtest uses it to print quaternions in failure messages).
std::ostream& operator<<(std::ostream& out, const Quaternion& q);

}  // namespace versor
