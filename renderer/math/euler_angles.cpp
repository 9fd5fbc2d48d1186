// Euler angles: composing three axis turns, and extracting them again through the rotation
// matrix with one formula for all twelve order/convention pairs.
#include "renderer/math/euler_angles.h"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <numbers>
#include <utility>

#include "renderer/core/error.h"
#include "renderer/math/degrees.h"
#include "renderer/math/rotation_matrix.h"

namespace versor {
namespace {

// The axes of the three turns in the order they are applied about FIXED axes: the order itself
// for extrinsic, reversed for intrinsic (intrinsic ABC = extrinsic CBA).
std::array<int, 3> fixedAxisSequence(EulerOrder order, EulerConvention convention) {
    std::array<int, 3> axes{};
    switch (order) {
        case EulerOrder::XYZ: axes = {0, 1, 2}; break;
        case EulerOrder::XZY: axes = {0, 2, 1}; break;
        case EulerOrder::YXZ: axes = {1, 0, 2}; break;
        case EulerOrder::YZX: axes = {1, 2, 0}; break;
        case EulerOrder::ZXY: axes = {2, 0, 1}; break;
        case EulerOrder::ZYX: axes = {2, 1, 0}; break;
    }
    if (convention == EulerConvention::Intrinsic) std::swap(axes[0], axes[2]);
    return axes;
}

void requireFinite(const EulerAngles& a, std::string_view context) {
    if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(a.z))
        throw MathError(fmt::format("{}: expected finite Euler angles, found ({}, {}, {})", context, a.x, a.y, a.z));
}

// The turn about coordinate axis `axis` whose half angle has sine and cosine `half`.
Quaternion axisTurn(int axis, const SinCos& half) {
    Quaternion q{0, 0, 0, half.cos};
    q[static_cast<std::size_t>(axis)] = half.sin;
    return q;
}

// halfAngles[a] = sin and cos of half the angle about axis a.
Quaternion compose(const std::array<SinCos, 3>& halfAngles, EulerOrder order, EulerConvention convention) {
    const std::array<int, 3> s = fixedAxisSequence(order, convention);
    const auto turn = [&](int i) { return axisTurn(s[i], halfAngles[static_cast<std::size_t>(s[i])]); };
    return turn(2) * turn(1) * turn(0);
}

// Angles (A, B, C) with M = Rz(C) Ry(B) Rx(A), the canonical extrinsic XYZ case. At lock
// (cos B below kGimbalLockCosine) B is snapped to +-pi/2 and the angle named by `zeroAtLock`
// (0 = A, 2 = C) is 0. The other outer angle is then computed from the one already known and
// the rest of M (as in Day, "Extracting Euler Angles from a Rotation Matrix"), so M is
// reproduced to rounding even where the first outer angle is ill-conditioned near lock.
std::array<double, 3> canonicalAngles(const Mat3& m, int zeroAtLock) {
    const auto& a = m.m;
    if (zeroAtLock == 2) {
        const double cosB = std::hypot(a[0][0], a[1][0]);
        const bool lock = cosB < kGimbalLockCosine;
        const double b = lock ? std::copysign(std::numbers::pi / 2, -a[2][0]) : std::atan2(-a[2][0], cosB);
        const double c = lock ? 0.0 : std::atan2(a[1][0], a[0][0]);
        const double sc = std::sin(c), cc = std::cos(c);
        // Row 1 of Rz(-C) M = Ry(B) Rx(A) is (0, cos A, -sin A).
        return {std::atan2(sc * a[0][2] - cc * a[1][2], cc * a[1][1] - sc * a[0][1]), b, c};
    }
    const double cosB = std::hypot(a[2][1], a[2][2]);
    const bool lock = cosB < kGimbalLockCosine;
    const double b = lock ? std::copysign(std::numbers::pi / 2, -a[2][0]) : std::atan2(-a[2][0], cosB);
    const double aa = lock ? 0.0 : std::atan2(a[2][1], a[2][2]);
    const double sa = std::sin(aa), ca = std::cos(aa);
    // Column 1 of M Rx(-A) = Rz(C) Ry(B) is (-sin C, cos C, 0).
    return {aa, b, std::atan2(sa * a[0][2] - ca * a[0][1], ca * a[1][1] - sa * a[1][2])};
}

}  // namespace

Quaternion quaternionFromEuler(const EulerAngles& radians, EulerOrder order, EulerConvention convention) {
    requireFinite(radians, "quaternionFromEuler");
    const auto half = [](double angle) { return SinCos{std::sin(0.5 * angle), std::cos(0.5 * angle)}; };
    return compose({half(radians.x), half(radians.y), half(radians.z)}, order, convention);
}

Quaternion quaternionFromEulerDegrees(const EulerAngles& degrees, EulerOrder order, EulerConvention convention) {
    requireFinite(degrees, "quaternionFromEulerDegrees");
    return compose({sinCosDegrees(0.5 * degrees.x), sinCosDegrees(0.5 * degrees.y), sinCosDegrees(0.5 * degrees.z)},
                   order, convention);
}

EulerAngles toEuler(const Quaternion& q, EulerOrder order, EulerConvention convention) {
    const Mat3 r = toMat3(normalize(q, "toEuler"));
    // With P the permutation taking X, Y, Z to the fixed-axis sequence (i, j, k), a turn by t
    // about axis i is P Rx(s t) P^T, s = det P (an odd permutation is a reflection and flips
    // the sense of turning). So P^T R P = Rz(s c) Ry(s b) Rx(s a): the canonical case.
    const std::array<int, 3> s = fixedAxisSequence(order, convention);
    const bool even = (s[1] - s[0] + 3) % 3 == 1;
    const double sign = even ? 1.0 : -1.0;
    Mat3 canonical;
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col) canonical.m[row][col] = r.m[s[row]][s[col]];
    // The order's third axis is the last fixed axis for extrinsic, the first for intrinsic.
    const int zeroAtLock = convention == EulerConvention::Extrinsic ? 2 : 0;
    const std::array<double, 3> abc = canonicalAngles(canonical, zeroAtLock);
    std::array<double, 3> perAxis{};
    for (int i = 0; i < 3; ++i) perAxis[static_cast<std::size_t>(s[i])] = sign * abc[i];
    return {perAxis[0], perAxis[1], perAxis[2]};
}

EulerAngles toEulerDegrees(const Quaternion& q, EulerOrder order, EulerConvention convention) {
    const EulerAngles r = toEuler(q, order, convention);
    return {radiansToDegrees(r.x), radiansToDegrees(r.y), radiansToDegrees(r.z)};
}

std::string_view toString(EulerOrder order) {
    switch (order) {
        case EulerOrder::XYZ: return "XYZ";
        case EulerOrder::XZY: return "XZY";
        case EulerOrder::YXZ: return "YXZ";
        case EulerOrder::YZX: return "YZX";
        case EulerOrder::ZXY: return "ZXY";
        case EulerOrder::ZYX: return "ZYX";
    }
    return "?";
}

std::string_view toString(EulerConvention convention) {
    return convention == EulerConvention::Intrinsic ? "intrinsic" : "extrinsic";
}

}  // namespace versor
