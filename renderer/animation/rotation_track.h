// A keyed rotation as a function of the frame. This is where Versor's orientations move: keys
// are unit quaternions at frames, interpolated by slerp (the default), nlerp, squad, step or
// by interpolating Euler angles, held constant before the first key and after the last.
//
// Signs: q and -q are one rotation, but interpolating from q1 to q2 or to -q2 takes opposite
// arcs. On construction each key is flipped onto the hemisphere of the one before it
// (q[i] . q[i-1] >= 0), so a user's choice of sign never makes an object turn the long way;
// with RotationPath::Long (slerp only) every segment deliberately takes the long arc instead.
// Every value returned is unit length.
#pragma once

#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "renderer/math/euler_angles.h"
#include "renderer/math/quaternion.h"
#include "renderer/math/quaternion_interpolation.h"

namespace versor {

/// How a RotationTrack moves between two keys.
enum class RotationInterpolation {
    Slerp,  ///< constant angular speed along the great arc (quaternion_interpolation.h)
    Nlerp,  ///< the same arc, normalized linear blend: faster mid-segment than at the keys
    Squad,  ///< Shoemake's squad: smooth (C1) through all keys, not constant speed
    Step,   ///< holds each key's rotation until the next key's frame
    Euler,  ///< linear blend of the keys' Euler angles: uneven speed, and gimbal lock
    /// glTF's CUBICSPLINE: cubic Hermite on the four components with each key's own in and out
    /// tangents, then normalized. Keys keep their signs (the tangents are given for them).
    CubicSpline,
};

/// The scene format's name of a method: "slerp", "nlerp", "squad", "step" or "euler".
std::string_view toString(RotationInterpolation interpolation);

/// The Euler sequence an Euler-interpolated track blends angles in.
struct EulerSequence {
    EulerOrder order = EulerOrder::XYZ;
    EulerConvention convention = EulerConvention::Extrinsic;
};

/// A rotation at one frame.
struct RotationKey {
    double frame = 0;
    /// Unit length.
    Quaternion rotation = Quaternion::identity();
    /// The key's Euler angles in radians when the user wrote it as Euler angles in the track's
    /// sequence; an Euler track blends these as written (so 0 to 360 degrees is a full turn).
    /// Otherwise an Euler track derives them from `rotation`, each angle unwrapped to within pi
    /// of the previous key's.
    std::optional<EulerAngles> eulerRadians;
};

/// A key's tangents for RotationInterpolation::CubicSpline, componentwise in quaternion units
/// per frame: `in` ends the segment before the key, `out` starts the one after it.
struct QuaternionTangents {
    Quaternion in{0, 0, 0, 0};
    Quaternion out{0, 0, 0, 0};
};

/// A rotation over the frames.
class RotationTrack {
public:
    /// A rotation that never changes.
    explicit RotationTrack(const Quaternion& constant = Quaternion::identity());
    /// Keys with strictly increasing, finite frames and unit rotations, at least one (the loader
    /// checks this first and reports it with the key's place in the file; here it is a
    /// std::invalid_argument, a bug, as is RotationPath::Long with anything but Slerp). "Unit"
    /// accepts a squared length within 1e-9 of 1: a key unit to rounding (4 ulps) keeps its
    /// bits, one further off is renormalized.
    RotationTrack(std::vector<RotationKey> keys, RotationInterpolation interpolation,
                  RotationPath path = RotationPath::Shortest, EulerSequence euler = {});
    /// A CubicSpline track: keys as above (not sign-chained) and one pair of finite tangents per
    /// key (else a std::invalid_argument). Segment i is glTF's cubic Hermite
    /// h00 q_i + h10 L out_i + h01 q_i+1 + h11 L in_i+1, L its length in frames, normalized; where
    /// that sum is zero (tangents that cancel the keys), the segment's first key.
    RotationTrack(std::vector<RotationKey> keys, std::vector<QuaternionTangents> tangents);

    /// The rotation at `frame` (any finite number; clamped to the keyed range), unit length.
    /// At a key's frame it is that key's rotation exactly (after chaining; for Euler tracks,
    /// the composition of the key's angles). A non-finite frame is a MathError. O(log n) in the
    /// number of keys.
    Quaternion at(double frame) const;

    /// True when the rotation is the same at every frame: one key, or (Shortest path) every key
    /// the same quaternion after chaining and, for Euler tracks, the same angles. A constant
    /// track's at() returns the same bits at every frame.
    bool isConstant() const;

    /// The keys after sign chaining.
    std::span<const RotationKey> keys() const { return m_keys; }
    RotationInterpolation interpolation() const { return m_interpolation; }
    RotationPath path() const { return m_path; }
    /// The sequence the keys' eulerRadians are in, which an Euler track blends in (for the
    /// other methods, the one an Euler blend of these keys would use).
    EulerSequence eulerSequence() const { return m_euler; }

private:
    // The squad control points, Euler angles and constancy, from the checked, chained keys.
    void precompute();
    // The track's value at key i.
    Quaternion keyValue(std::size_t i) const;

    std::vector<RotationKey> m_keys;
    RotationInterpolation m_interpolation = RotationInterpolation::Slerp;
    RotationPath m_path = RotationPath::Shortest;
    EulerSequence m_euler;
    // Precomputed for Squad: control points of the chained keys.
    SquadKeys m_squad;
    // Precomputed for Euler: each key's angles in radians, unwrapped.
    std::vector<EulerAngles> m_eulerRadians;
    // CubicSpline: each key's tangents.
    std::vector<QuaternionTangents> m_tangents;
    bool m_constant = true;
};

}  // namespace versor
