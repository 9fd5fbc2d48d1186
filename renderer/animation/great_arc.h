// How far a rotation track's motion is from the great arc between its keys: the shortest
// (constant-speed) way from one key to the next, which slerp follows and other interpolations
// leave. `versor inspect` prints this for every keyed rotation, beside what blending the same
// keys' Euler angles would give, which is how far Euler blending strays.
#pragma once

#include <cstddef>

#include "renderer/animation/rotation_track.h"

namespace versor {

/// One frame of a rotation track against the great arc of the segment the frame is in.
struct GreatArcPosition {
    /// The segment from keys()[segment] to keys()[segment + 1]: the one whose first key is the
    /// last at or before the frame (the last segment at and after the last key).
    std::size_t segment = 0;
    /// How far through the segment the frame is, in [0, 1] (0 before the first key, 1 after
    /// the last, where the track holds its end keys).
    double fraction = 0;
    /// The turn along the great arc from the segment's first key to its second, in radians: in
    /// [0, pi] on the shortest path, in [pi, 2 pi] on the long one.
    double arcRadians = 0;
    /// The angle of the turn from the segment's first key to the track's rotation, in [0, pi]
    /// (a slerp's is fraction * arcRadians while that is at most pi).
    double turnedRadians = 0;
    /// The angle between the track's rotation and the great arc's point at the same fraction
    /// (the slerp of the two keys). 0 for slerp; for nlerp and squad it counts their easing
    /// along the arc as well as any step off it.
    double offRadians = 0;
    /// The same angle for a linear blend of the two keys' Euler angles (as written, in the
    /// track's eulerSequence(), or derived from the keys): what Euler blending would lose.
    double eulerBlendOffRadians = 0;
};

/// Measures a track against its great arcs at any frame.
class GreatArcMeter {
public:
    /// For a track of at least two keys (std::invalid_argument otherwise: one key has no arc).
    explicit GreatArcMeter(const RotationTrack& track);

    /// The track at `frame` against its segment's great arc. A non-finite frame is a MathError.
    GreatArcPosition at(double frame) const;

private:
    RotationTrack m_track;
    // The same keys blended as Euler angles in the track's sequence.
    RotationTrack m_eulerBlend;
};

}  // namespace versor
