// Seeded random rotations, Imath conversions and angle helpers shared by the animation tests.
#pragma once

#include <Imath/ImathMatrix.h>
#include <Imath/ImathQuat.h>
#include <Imath/ImathVec.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include "renderer/math/mat4.h"
#include "renderer/math/quaternion.h"
#include "renderer/math/vec3.h"

namespace versor::animation_test {

inline constexpr double kPi = std::numbers::pi;

/// Deterministic numbers: mt19937_64 is specified bit for bit by the standard, and the
/// conversion to [0, 1) is ours (the standard distributions are implementation-defined).
class Random {
public:
    explicit Random(std::uint64_t seed) : m_engine(seed) {}

    /// Uniform in [0, 1).
    double uniform() { return static_cast<double>(m_engine() >> 11) * 0x1p-53; }
    /// Uniform in [lo, hi).
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

    /// A rotation uniform on SO(3) (Shoemake, Graphics Gems III), with a random sign.
    Quaternion rotation() {
        const double u1 = uniform(), a = 2 * kPi * uniform(), b = 2 * kPi * uniform();
        const double r1 = std::sqrt(1 - u1), r2 = std::sqrt(u1);
        return {r1 * std::sin(a), r1 * std::cos(a), r2 * std::sin(b), r2 * std::cos(b)};
    }

    /// A uniform unit vector.
    Vec3 direction() {
        const double z = uniform(-1, 1), phi = 2 * kPi * uniform();
        const double r = std::sqrt(1 - z * z);
        return {r * std::cos(phi), r * std::sin(phi), z};
    }

    /// Components uniform in [lo, hi).
    Vec3 vector(double lo, double hi) { return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)}; }

private:
    std::mt19937_64 m_engine;
};

/// Ours [x, y, z, w] to Imath's (r, v) = (w, (x, y, z)).
inline Imath::Quatd toImath(const Quaternion& q) { return Imath::Quatd(q.w, q.x, q.y, q.z); }

/// T * R * S for column vectors, built by Imath: its matrices are for row vectors (v' = v M),
/// where scaling first is S * R * T, and the column-vector matrix is the transpose.
inline Mat4 imathTrs(const Imath::V3d& t, const Imath::Quatd& r, const Imath::V3d& s) {
    Imath::M44d scale, translation;
    scale.setScale(s);
    translation.setTranslation(t);
    const Imath::M44d rowVector = scale * r.toMatrix44() * translation;
    Mat4 m;
    for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 4; ++col) m.m[row][col] = rowVector[col][row];
    return m;
}

/// The rotation by `radians` about the unit axis `axis`, written out directly.
inline Quaternion turn(const Vec3& axis, double radians) {
    return {axis * std::sin(0.5 * radians), std::cos(0.5 * radians)};
}

/// The rotation vector (unit axis times angle in [0, pi]) of a^-1 b: the turn, about an axis
/// of a's body frame, that takes a to b (twice the vector part of log(a^-1 b)).
inline Vec3 relativeRotationVector(const Quaternion& a, const Quaternion& b) {
    Quaternion d = conjugate(a) * b;
    if (d.w < 0) d = -d;
    const Vec3 v = d.vectorPart();
    const double s = std::sqrt(dot(v, v));
    if (s == 0) return {0, 0, 0};
    return v * (2.0 * std::atan2(s, d.w) / s);
}

}  // namespace versor::animation_test
