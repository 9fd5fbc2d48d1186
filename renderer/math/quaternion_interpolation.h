// Interpolating rotations: slerp (the course notes' form, and the robust one animation uses),
// nlerp, and Shoemake's squad for smooth motion through more than two keys. The conventions of
// the rotation library are stated in quaternion.h.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "renderer/math/quaternion.h"

namespace versor {

/// Which of the two arcs between two rotations to follow. q and -q are one rotation, so from a
/// to b there is a short arc (turning by the angle theta in [0, pi] between them) and a long one
/// (turning by 2 pi - theta the other way round).
enum class RotationPath { Shortest, Long };

/// Slerp exactly as the course notes (and most textbooks) write it:
///     sin(phi (1 - t)) / sin(phi) q1 + sin(phi t) / sin(phi) q2,  cos(phi) = q1 . q2.
/// No sign flip (it takes the long way round when q1 . q2 < 0), no normalization, and it is
/// UNDEFINED (0/0, NaN) when phi = 0 or pi, i.e. for equal or opposite keys, and when rounding
/// puts q1 . q2 outside [-1, 1]. Kept as the reference slerp() is tested against; do not
/// animate with it.
Quaternion slerpTextbook(const Quaternion& q1, const Quaternion& q2, double t);

/// Spherical linear interpolation from the rotation a (t = 0) to b (t = 1) at constant angular
/// speed: the turn made between t1 and t2 is |t2 - t1| times the whole turn. Shortest takes the
/// short arc (b's sign is flipped first when a . b < 0), Long the other one. a and b need not
/// be unit: they are normalized first, so a zero or non-finite key, or a non-finite t, is a
/// MathError. The result is unit. t outside [0, 1] extrapolates along the same arc.
///
/// It is accurate for every angle theta between the keys (after the sign choice), with no
/// threshold below which an approximation takes over. It measures the chords |b - a| =
/// 2 sin(theta/2) and |b + a| = 2 cos(theta/2), not a . b = cos(theta). On arcs up to
/// theta = pi/2 (every shortest path) the result is the textbook form with theta =
/// 2 asin(|b - a| / 2) and sin(theta) = |b - a| |b + a| / 2, which stay accurate as theta -> 0
/// where acos(a . b) does not; on longer arcs, where b nears -a and those terms would cancel
/// (theta = 2 atan2(|b - a|, |b + a|) there), it is
/// cos(t theta) a + sin(t theta) u with u the unit direction of b orthogonal to a, taken from
/// b + a. The long path between equal rotations (b = -a after the flip) lies in no defined
/// plane; it is then a full turn about a's own x axis: a * (sin(pi t) i + cos(pi t)).
Quaternion slerp(const Quaternion& a, const Quaternion& b, double t, RotationPath path = RotationPath::Shortest);

/// Normalized linear interpolation on the short arc: normalize((1 - t) a + t b) with b's sign
/// chosen so that a . b >= 0. Cheaper than slerp and with the same path, but not at constant
/// speed. Inputs are normalized first; zero or non-finite keys, or a non-finite t, are a
/// MathError.
Quaternion nlerp(const Quaternion& a, const Quaternion& b, double t);

/// Keys prepared once for squad: normalized, each on the hemisphere of the one before (so every
/// segment takes the short arc), and Shoemake's control point for each.
struct SquadKeys {
    std::vector<Quaternion> keys;      ///< the input keys, unit, signs chained
    std::vector<Quaternion> controls;  ///< controls[i] = s_i, the control point of keys[i]
};

/// Prepares keys for squad. With q_i the chained keys,
///     s_i = q_i exp(-(log(q_i^-1 q_{i+1}) + log(q_i^-1 q_{i-1})) / 4),
/// where the end keys are duplicated (q_{-1} = q_0, q_n = q_{n-1}), which makes the tangent
/// continuous at every inner key. No keys, or a zero or non-finite key, is a MathError naming
/// the key.
SquadKeys squadControlPoints(std::span<const Quaternion> keys);

/// Shoemake's squad from q0 (t = 0) to q1 (t = 1) with control points s0, s1:
///     slerp(slerp(q0, q1, t), slerp(s0, s1, t), 2 t (1 - t)),
/// where each slerp follows the arc between its arguments as given (no sign flip), as the
/// construction requires; the keys must be chained as squadControlPoints does. Inputs are
/// normalized; zero or non-finite ones, or a non-finite t, are a MathError.
Quaternion squad(const Quaternion& q0, const Quaternion& q1, const Quaternion& s0, const Quaternion& s1, double t);

/// squad on segment `segment` (from keys.keys[segment] to keys.keys[segment + 1]) at t in
/// [0, 1]. A single key is returned as is. A segment past the last is a MathError.
Quaternion squad(const SquadKeys& keys, std::size_t segment, double t);

}  // namespace versor
