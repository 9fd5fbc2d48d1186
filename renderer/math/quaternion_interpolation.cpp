// Slerp, nlerp and squad.
#include "renderer/math/quaternion_interpolation.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "renderer/core/error.h"

namespace versor {
namespace {

// The hot paths below are forced inline: slerp is a chain of dependent steps, and a call that
// passes quaternions through memory adds its latency to every one. Throwing stays out of line.
[[noreturn, gnu::noinline, gnu::cold]] void throwNonFiniteParameter(double t, std::string_view context) {
    throw MathError(fmt::format("{}: expected a finite interpolation parameter, found {}", context, t));
}

[[gnu::always_inline]] inline void requireFiniteParameter(double t, std::string_view context) {
    if (!std::isfinite(t)) throwNonFiniteParameter(t, context);
}

// q / |q| for a key. Keys are nearly always unit already, to a few ulps; then one Newton step
// for 1/sqrt(n2) about 1, q (3 - n2) / 2, is exact to 3/8 (n2 - 1)^2 < 4e-19 and needs neither
// square root nor division, which matters on slerp's critical path. Anything else takes
// normalize(), with its checks.
[[gnu::always_inline]] inline Quaternion normalizeKey(const Quaternion& q, std::string_view context) {
    const double n2 = lengthSquared(q);
    if (std::abs(n2 - 1.0) < 0x1p-30) return q * (1.5 - 0.5 * n2);
    return normalize(q, context);
}

// From the unit quaternion a along the great circle through the unit quaternion b, by t times
// the angle theta in [0, pi] between them (the arc as given: no sign flip).
[[gnu::always_inline]] inline Quaternion slerpArc(const Quaternion& a, const Quaternion& b, double t) {
    const Quaternion diff = b - a, sum = b + a;
    // |b - a| = 2 sin(theta/2) and |b + a| = 2 cos(theta/2): both accurate at every angle.
    const double lengthDiff = length(diff), lengthSum = length(sum);
    Quaternion r;
    if (lengthDiff <= lengthSum) {
        // theta <= pi/2 (every shortest path), so sin(theta/2) <= 1/sqrt(2), where asin is
        // well-conditioned (and cheaper than atan2). Then the textbook form
        //     sin((1 - t) theta) / sin(theta) a + sin(t theta) / sin(theta) b,
        // with sin(theta) = 2 sin(theta/2) cos(theta/2) = |b - a| |b + a| / 2, accurate at every
        // angle, where sin(acos(a . b)) is not near 0. With a . b >= 0 the two terms never
        // cancel. Below theta ~ 1e-8, sin(x) rounds to x, so the coefficients ARE 1 - t and t
        // to the last bit; they are written so below 2^-500 (not an approximation), which
        // also keeps 0 / 0 away at theta = 0.
        const double theta = 2.0 * std::asin(0.5 * lengthDiff);
        double c1 = 1.0 - t, c2 = t;
        if (lengthDiff > 0x1p-500) {
            const double inverseSin = 2.0 / (lengthDiff * lengthSum);
            c1 = std::sin((1.0 - t) * theta) * inverseSin;
            c2 = std::sin(t * theta) * inverseSin;
        }
        r = c1 * a + c2 * b;
    } else {
        // theta > pi/2: as b nears -a the two terms above would cancel. Turn instead by
        // t theta towards u, the unit direction of b orthogonal to a, taken from b + a (which
        // has the same orthogonal part as b and is computed exactly when b is near -a).
        const double theta = 2.0 * std::atan2(lengthDiff, lengthSum);
        const Quaternion orthogonal = sum - dot(a, sum) * a;
        const double lengthOrthogonal = length(orthogonal);
        // b = -a exactly: no plane is defined; turn about a's own x axis.
        const Quaternion u = lengthOrthogonal > 0 ? orthogonal / lengthOrthogonal : a * Quaternion{1, 0, 0, 0};
        const double phi = t * theta;
        r = std::cos(phi) * a + std::sin(phi) * u;
    }
    // r is unit up to rounding; make it unit to the last ulps.
    return normalizeKey(r, "slerp");
}

}  // namespace

Quaternion slerpTextbook(const Quaternion& q1, const Quaternion& q2, double t) {
    const double phi = std::acos(dot(q1, q2));
    const double s = std::sin(phi);
    return (std::sin(phi * (1.0 - t)) / s) * q1 + (std::sin(phi * t) / s) * q2;
}

Quaternion slerp(const Quaternion& a, const Quaternion& b, double t, RotationPath path) {
    requireFiniteParameter(t, "slerp");
    const Quaternion ua = normalizeKey(a, "slerp: first key");
    const Quaternion ub = normalizeKey(b, "slerp: second key");
    // Choose b's sign first, before anything depends on the angle: a . b >= 0 for the short
    // arc, <= 0 for the long one (at 0 both arcs are half turns). Multiplying by the sign
    // rather than branching keeps random signs from costing a mispredicted branch.
    const double sign = std::copysign(1.0, dot(ua, ub));
    return slerpArc(ua, ub * (path == RotationPath::Shortest ? sign : -sign), t);
}

Quaternion nlerp(const Quaternion& a, const Quaternion& b, double t) {
    requireFiniteParameter(t, "nlerp");
    const Quaternion ua = normalizeKey(a, "nlerp: first key");
    Quaternion ub = normalizeKey(b, "nlerp: second key");
    if (dot(ua, ub) < 0) ub = -ub;
    // With a . b >= 0, (1 - t) a + t b is never zero.
    return normalize(ua + t * (ub - ua));
}

SquadKeys squadControlPoints(std::span<const Quaternion> keys) {
    if (keys.empty()) throw MathError("squadControlPoints: expected at least one key, found none");
    SquadKeys result;
    result.keys.reserve(keys.size());
    for (std::size_t i = 0; i < keys.size(); ++i) {
        Quaternion q = normalize(keys[i], fmt::format("squadControlPoints: key {}", i));
        if (i > 0 && dot(result.keys.back(), q) < 0) q = -q;
        result.keys.push_back(q);
    }
    const std::vector<Quaternion>& q = result.keys;
    const std::size_t last = q.size() - 1;
    result.controls.reserve(q.size());
    for (std::size_t i = 0; i < q.size(); ++i) {
        const Quaternion& prev = q[i == 0 ? 0 : i - 1];
        const Quaternion& next = q[std::min(i + 1, last)];
        const Quaternion inv = conjugate(q[i]);
        // Both logs are of unit quaternions, hence pure; keep only their vector parts so that
        // rounding in ln|.| adds no scale.
        const Vec3 tangent = log(inv * next).vectorPart() + log(inv * prev).vectorPart();
        result.controls.push_back(normalize(q[i] * exp(Quaternion::pure(tangent * -0.25))));
    }
    return result;
}

Quaternion squad(const Quaternion& q0, const Quaternion& q1, const Quaternion& s0, const Quaternion& s1, double t) {
    requireFiniteParameter(t, "squad");
    const Quaternion a = slerpArc(normalizeKey(q0, "squad: first key"), normalizeKey(q1, "squad: second key"), t);
    const Quaternion b =
        slerpArc(normalizeKey(s0, "squad: first control point"), normalizeKey(s1, "squad: second control point"), t);
    return slerpArc(a, b, 2.0 * t * (1.0 - t));
}

Quaternion squad(const SquadKeys& keys, std::size_t segment, double t) {
    if (keys.keys.size() == 1 && segment == 0) return keys.keys[0];
    if (segment + 1 >= keys.keys.size() || keys.controls.size() != keys.keys.size())
        throw MathError(fmt::format("squad: segment {} does not exist; there are {} keys and {} control points",
                                    segment, keys.keys.size(), keys.controls.size()));
    return squad(keys.keys[segment], keys.keys[segment + 1], keys.controls[segment], keys.controls[segment + 1], t);
}

}  // namespace versor
