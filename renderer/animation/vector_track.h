// A keyed 3-vector (an object's translation or scale) as a function of the frame: linear,
// stepped, smooth (Hermite with Catmull-Rom tangents) or a cubic spline with given tangents
// (glTF's CUBICSPLINE) between keys, held constant before the first key and after the last.
#pragma once

#include <span>
#include <vector>

#include "renderer/math/vec3.h"

namespace versor {

/// How a VectorTrack moves between two keys.
enum class VectorInterpolation {
    Linear,       ///< straight line at constant speed
    Step,         ///< holds each key's value until the next key's frame
    Smooth,       ///< cubic Hermite through every key, tangents (p[i+1] - p[i-1]) / (f[i+1] - f[i-1])
    CubicSpline,  ///< cubic Hermite through every key with each key's own in and out tangents
};

/// A vector's value at one frame.
struct VectorKey {
    double frame = 0;
    Vec3 value;
};

/// A key's tangents for VectorInterpolation::CubicSpline, in value per frame: `in` ends the
/// segment before the key, `out` starts the one after it.
struct VectorTangents {
    Vec3 in;
    Vec3 out;
};

/// A translation or scale over the frames.
class VectorTrack {
public:
    /// A value that never changes.
    explicit VectorTrack(const Vec3& constant = {0, 0, 0});
    /// Keys with strictly increasing, finite frames and finite values, at least one (the loader
    /// checks this first and reports it with the key's place in the file; here it is a
    /// std::invalid_argument, a bug).
    VectorTrack(std::vector<VectorKey> keys, VectorInterpolation interpolation);
    /// A CubicSpline track: keys as above and one pair of finite tangents per key (else a
    /// std::invalid_argument). Segment i is glTF's cubic Hermite, p(u) = h00 p_i + h10 L out_i
    /// + h01 p_i+1 + h11 L in_i+1 with L the segment's length in frames.
    VectorTrack(std::vector<VectorKey> keys, std::vector<VectorTangents> tangents);

    /// The value at `frame` (any finite number; clamped to the keyed range). The keys are met
    /// exactly, and a hold between two equal Linear keys stays bit-identical. A non-finite frame
    /// is a MathError. O(log n) in the number of keys.
    Vec3 at(double frame) const;

    /// True when the value is the same at every frame.
    bool isConstant() const;

    std::span<const VectorKey> keys() const { return m_keys; }
    VectorInterpolation interpolation() const { return m_interpolation; }

private:
    std::vector<VectorKey> m_keys;
    VectorInterpolation m_interpolation = VectorInterpolation::Linear;
    // Every key has the same value.
    bool m_constant = true;
    // Smooth and CubicSpline: each key's tangent in value per frame, the one leaving it.
    std::vector<Vec3> m_tangents;
    // CubicSpline only: the tangent arriving at each key.
    std::vector<Vec3> m_inTangents;
};

}  // namespace versor
