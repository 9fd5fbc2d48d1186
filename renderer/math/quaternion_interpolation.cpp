// Slerp, nlerp and squad.
#include "renderer/math/quaternion_interpolation.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "renderer/core/error.h"

namespace versor {
namespace {

void requireFiniteParameter(double t, std::string_view context) {
    if (!std::isfinite(t)) throw MathError(fmt::format("{}: expected a finite interpolation parameter, found {}", context, t));
}

// sin(x) / x for every x: sin is correctly rounded near 0, so only x = 0 needs the limit.
double sinc(double x) { return x == 0 ? 1.0 : std::sin(x) / x; }

// From the unit quaternion a along the great circle through the unit quaternion b, by t times
// the angle theta in [0, pi] between them (the arc as given: no sign flip).
Quaternion slerpArc(const Quaternion& a, const Quaternion& b, double t) {
    const Quaternion diff = b - a, sum = b + a;
    const double lengthDiff = length(diff), lengthSum = length(sum);
    // |b - a| = 2 sin(theta/2), |b + a| = 2 cos(theta/2): accurate at every angle.
    const double theta = 2.0 * std::atan2(lengthDiff, lengthSum);
    Quaternion r;
    if (lengthDiff <= lengthSum) {
        // theta <= pi/2 (every shortest path): the textbook form times theta / sin(theta),
        // a common factor the normalization below removes. The coefficients stay bounded and
        // well-conditioned for every theta down to 0, and a . b >= 0 means no cancellation.
        r = ((1.0 - t) * sinc((1.0 - t) * theta)) * a + (t * sinc(t * theta)) * b;
    } else {
        // theta > pi/2: as b nears -a the two terms above would cancel. Turn instead by
        // t theta towards u, the unit direction of b orthogonal to a, taken from b + a (which
        // has the same orthogonal part as b and is computed exactly when b is near -a).
        const Quaternion orthogonal = sum - dot(a, sum) * a;
        const double lengthOrthogonal = length(orthogonal);
        // b = -a exactly: no plane is defined; turn about a's own x axis.
        const Quaternion u = lengthOrthogonal > 0 ? orthogonal / lengthOrthogonal : a * Quaternion{1, 0, 0, 0};
        const double phi = t * theta;
        r = std::cos(phi) * a + std::sin(phi) * u;
    }
    return r / length(r);
}

}  // namespace

Quaternion slerpTextbook(const Quaternion& q1, const Quaternion& q2, double t) {
    const double phi = std::acos(dot(q1, q2));
    const double s = std::sin(phi);
    return (std::sin(phi * (1.0 - t)) / s) * q1 + (std::sin(phi * t) / s) * q2;
}

Quaternion slerp(const Quaternion& a, const Quaternion& b, double t, RotationPath path) {
    requireFiniteParameter(t, "slerp");
    const Quaternion ua = normalize(a, "slerp: first key");
    Quaternion ub = normalize(b, "slerp: second key");
    // Choose b's sign first, before anything depends on the angle.
    const double d = dot(ua, ub);
    if (path == RotationPath::Shortest ? d < 0 : d > 0) ub = -ub;
    return slerpArc(ua, ub, t);
}

Quaternion nlerp(const Quaternion& a, const Quaternion& b, double t) {
    requireFiniteParameter(t, "nlerp");
    const Quaternion ua = normalize(a, "nlerp: first key");
    Quaternion ub = normalize(b, "nlerp: second key");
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
    const Quaternion a = slerpArc(normalize(q0, "squad: first key"), normalize(q1, "squad: second key"), t);
    const Quaternion b = slerpArc(normalize(s0, "squad: first control point"),
                                  normalize(s1, "squad: second control point"), t);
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
