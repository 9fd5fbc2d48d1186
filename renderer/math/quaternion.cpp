// Quaternion operations with error paths or transcendental functions; the cheap algebra is
// inline in quaternion.h.
#include "renderer/math/quaternion.h"

#include <fmt/format.h>

#include <algorithm>
#include <ostream>

#include "renderer/core/error.h"
#include "renderer/math/degrees.h"

namespace versor {
namespace {

[[noreturn]] void throwNotARotation(std::string_view context, const Quaternion& q) {
    const char* problem = isFinite(q) ? "zero length" : "a non-finite component";
    throw MathError(
        fmt::format("{}: expected a finite non-zero quaternion, found {} ({})", context, toString(q), problem));
}

void requireFiniteNonZero(const Quaternion& q, std::string_view context) {
    if (!isFinite(q) || (q.x == 0 && q.y == 0 && q.z == 0 && q.w == 0)) throwNotARotation(context, q);
}

// q * 2^-e, with 2^e the power of two just below the largest |component|: exact (bar
// components that are negligible anyway) and leaves a length in [1, 2], whose square neither
// overflows nor underflows. q must be finite and non-zero.
Quaternion rescaled(const Quaternion& q, int& e) {
    e = std::ilogb(std::max({std::abs(q.x), std::abs(q.y), std::abs(q.z), std::abs(q.w)}));
    return {std::scalbn(q.x, -e), std::scalbn(q.y, -e), std::scalbn(q.z, -e), std::scalbn(q.w, -e)};
}

// v / |v| for a finite non-zero v, exact-scaled first so that tiny or huge vectors keep every
// digit.
Vec3 direction(const Vec3& v) {
    const int e = std::ilogb(std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}));
    const Vec3 s{std::scalbn(v.x, -e), std::scalbn(v.y, -e), std::scalbn(v.z, -e)};
    return s / length(s);
}

Vec3 rotationAxis(const Vec3& axis, std::string_view context) {
    if (!isFinite(axis) || (axis.x == 0 && axis.y == 0 && axis.z == 0))
        throw MathError(fmt::format("{}: expected a finite non-zero rotation axis, found ({}, {}, {})", context, axis.x,
                                    axis.y, axis.z));
    return direction(axis);
}

void requireFiniteAngle(double angle, std::string_view context, std::string_view what) {
    if (!std::isfinite(angle)) throw MathError(fmt::format("{}: expected a finite {}, found {}", context, what, angle));
}

// The polar form of a non-zero finite q = |q| (cos(phi) + sin(phi) u), phi in [0, pi], with
// u = +x where it is arbitrary (q real).
struct Polar {
    double length;
    double phi;
    Vec3 axis;
};

Polar polar(const Quaternion& q, std::string_view context) {
    const Quaternion u = normalize(q, context);
    const Vec3 v = u.vectorPart();
    const double s = std::hypot(v.x, v.y, v.z);
    // atan2 keeps phi accurate at both ends, where acos(w) would lose half the digits.
    return {length(q), std::atan2(s, u.w), s == 0 ? Vec3{1, 0, 0} : direction(v)};
}

}  // namespace

namespace detail {

double lengthWithoutOverflow(const Quaternion& q) { return std::hypot(std::hypot(q.x, q.y), std::hypot(q.z, q.w)); }

Quaternion normalizeCarefully(const Quaternion& q, std::string_view context) {
    requireFiniteNonZero(q, context);
    int e = 0;
    const Quaternion r = rescaled(q, e);
    return r / std::sqrt(lengthSquared(r));
}

Quaternion inverseCarefully(const Quaternion& q) {
    requireFiniteNonZero(q, "inverse");
    // q = r 2^e, so q^-1 = r* / |r|^2 * 2^-e.
    int e = 0;
    const Quaternion r = rescaled(q, e);
    const Quaternion ri = conjugate(r) / lengthSquared(r);
    const Quaternion result{std::scalbn(ri.x, -e), std::scalbn(ri.y, -e), std::scalbn(ri.z, -e), std::scalbn(ri.w, -e)};
    if (!isFinite(result)) throw MathError(fmt::format("inverse: the inverse of {} overflows a double", toString(q)));
    return result;
}

}  // namespace detail

double AxisAngle::degrees() const { return radiansToDegrees(radians); }

Quaternion quaternionFromAxisAngle(const Vec3& axis, double radians) {
    const Vec3 u = rotationAxis(axis, "quaternionFromAxisAngle");
    requireFiniteAngle(radians, "quaternionFromAxisAngle", "angle");
    const double half = 0.5 * radians;
    return {u * std::sin(half), std::cos(half)};
}

Quaternion quaternionFromAxisAngleDegrees(const Vec3& axis, double degrees) {
    const Vec3 u = rotationAxis(axis, "quaternionFromAxisAngleDegrees");
    requireFiniteAngle(degrees, "quaternionFromAxisAngleDegrees", "angle");
    const SinCos half = sinCosDegrees(0.5 * degrees);
    return {u * half.sin, half.cos};
}

AxisAngle toAxisAngle(const Quaternion& q) {
    // Of q and -q (one rotation), take the one with w >= 0: its angle 2 phi is in [0, pi].
    Quaternion u = normalize(q, "toAxisAngle");
    if (u.w < 0) u = -u;
    const Vec3 v = u.vectorPart();
    const double s = std::hypot(v.x, v.y, v.z);
    if (s == 0) return {};
    return {direction(v), 2.0 * std::atan2(s, u.w)};
}

Quaternion exp(const Quaternion& q) {
    if (!isFinite(q)) throwNotARotation("exp", q);
    const double phi = std::hypot(q.x, q.y, q.z);
    // sin(phi)/phi is accurate for every phi > 0 (phi is exact and sin correctly rounded near
    // 0); only phi = 0 needs its limit.
    const double sinc = phi == 0 ? 1.0 : std::sin(phi) / phi;
    const double scale = std::exp(q.w);
    if (!std::isfinite(scale)) throw MathError(fmt::format("exp: e^w overflows a double for {}", toString(q)));
    return {q.vectorPart() * (sinc * scale), std::cos(phi) * scale};
}

Quaternion log(const Quaternion& q) {
    const Polar p = polar(q, "log");
    return {p.axis * p.phi, std::log(p.length)};
}

Quaternion pow(const Quaternion& q, double a) {
    const Polar p = polar(q, "pow");
    requireFiniteAngle(a, "pow", "exponent");
    const double scale = std::pow(p.length, a);
    if (!std::isfinite(scale))
        throw MathError(fmt::format("pow: |q|^a overflows a double for q = {}, a = {}", toString(q), a));
    const double angle = a * p.phi;
    return {p.axis * (std::sin(angle) * scale), std::cos(angle) * scale};
}

Vec3 rotateBySandwich(const Quaternion& q, const Vec3& v) {
    requireFiniteNonZero(q, "rotateBySandwich");
    return (q * Quaternion::pure(v) * inverse(q)).vectorPart();
}

double angularDistance(const Quaternion& a, const Quaternion& b) {
    const Quaternion ua = normalize(a, "angularDistance: first rotation");
    Quaternion ub = normalize(b, "angularDistance: second rotation");
    if (dot(ua, ub) < 0) ub = -ub;
    // |a - b| = 2 sin(theta/2) and |a + b| = 2 cos(theta/2) for the 4D angle theta between a
    // and b, and the rotation angle is 2 theta.
    return 4.0 * std::atan2(length(ua - ub), length(ua + ub));
}

std::string toString(const Quaternion& q) { return fmt::format("[{}, {}, {}, {}]", q.x, q.y, q.z, q.w); }

std::ostream& operator<<(std::ostream& out, const Quaternion& q) { return out << toString(q); }

}  // namespace versor
