// An object's (or the camera's) transform over the frames: a translation, a rotation and a
// scale track, evaluated separately, and a fixed pivot, multiplied as T * P * R * S * P^-1
// (see TrsTransform). Also the resampling of that
// motion onto the uniform time steps Embree's motion blur takes.
#pragma once

#include <memory>
#include <unordered_map>
#include <vector>

#include "renderer/animation/rotation_track.h"
#include "renderer/animation/vector_track.h"
#include "renderer/math/trs_transform.h"

namespace versor {

struct AnimatedTransform {
    VectorTrack translation{Vec3{0, 0, 0}};
    RotationTrack rotation;
    VectorTrack scale{Vec3{1, 1, 1}};
    /// The object-space point rotation and scale keep in place; the same at every frame.
    Vec3 pivot{0, 0, 0};
    /// The transform this one is relative to (a glTF node's parent), or none: the tracks above
    /// are then in the world. Shared by the children of one parent. The chain must compose
    /// into translation-rotation-scale parts at every frame (see composeTrs), which the glTF
    /// reader checks.
    std::shared_ptr<const AnimatedTransform> parent;
    /// at() gives scale 1 whatever the tracks and the parent say, while the position stays where
    /// the scaled parent puts it: a camera's pose under a scaled glTF node (a camera is rigid,
    /// and glTF viewers ignore its node's scale).
    bool dropsScale = false;

    /// A transform that never changes.
    static AnimatedTransform constant(const TrsTransform& transform);

    /// The parts at `frame` (fractional frames are in-between times, e.g. inside a shutter),
    /// composed with the parent's when there is one. Without a parent, exactly the tracks'
    /// values.
    TrsTransform at(double frame) const;

    /// at(frame).rotation, without evaluating the translation and scale.
    Quaternion rotationAt(double frame) const;

    /// True when no track changes over the frames, the parent's included.
    bool isConstant() const;
    /// True when the rotation, the parent's included, is the same at every frame.
    bool rotationIsConstant() const;
};

/// Transforms evaluated at one frame with their parents memoised: a parent shared by many
/// children (a glTF node's, and each of its ancestors) is evaluated once for the frame instead of
/// once per child, which through a chain of k animated ancestors makes n children cost n + k
/// evaluations rather than n (k + 1). at(t) is t.at(frame), bit for bit: the same operations in
/// the same order, only not repeated. Parents are known by address, so every transform given
/// must outlive this object and stay unchanged while it is used (one frame's evaluation).
class TransformsAtFrame {
public:
    explicit TransformsAtFrame(double frame) : m_frame(frame) {}

    /// transform.at(frame).
    TrsTransform at(const AnimatedTransform& transform);

private:
    double m_frame;
    std::unordered_map<const AnimatedTransform*, TrsTransform> m_parents;
};

/// The most a rotation may turn between two consecutive motion-blur time steps. Embree slerps
/// the rotation between steps, so steps must be well under 180 degrees apart for its short
/// arc to be ours; at 15 degrees the transform between steps also stays within 1% of the
/// track's own curve for squad, nlerp and Euler tracks.
inline constexpr double kMaxMotionStepDegrees = 15.0;

/// Embree's limit on time steps per geometry.
inline constexpr int kMaxMotionSteps = 129;

/// The transform at N uniform times from frame `open` to frame `close` (open < close, both
/// finite; N >= 2): the fewest steps so that no step turns more than kMaxMotionStepDegrees,
/// capped at kMaxMotionSteps. A constant transform gives 2 equal steps.
///
/// Step i is transform.at(open + i * dt), dt = (close - open) / (N - 1), except that the last
/// is at(close) exactly. A step's turn is the length of the rotation's path over it, measured
/// through the rotation at 8 (kMaxMotionSteps - 1) + 1 uniform times over [open, close] (at
/// least 8 inside every step), so a rotation that turns away and back within one step counts
/// its whole excursion; translation and scale do not add steps. open >= close or a non-finite
/// bound is a std::invalid_argument (a bug: the loader checks the shutter).
std::vector<TrsTransform> motionSteps(const AnimatedTransform& transform, double open, double close);

/// motionSteps' steps with what the choice found, for callers that warn about motion too fast
/// for the step limit.
struct MotionSampling {
    std::vector<TrsTransform> steps;  ///< the transforms, as motionSteps returns them
    double maxStepDegrees = 0;        ///< the widest turn of one step, as measured
    /// Even kMaxMotionSteps steps leave some step turning more than kMaxMotionStepDegrees (by
    /// maxStepDegrees; past 180 Embree's short arc between steps is the wrong way round).
    bool capped = false;
};

/// As motionSteps, with the measured widest step and whether the step limit was reached.
MotionSampling sampleMotion(const AnimatedTransform& transform, double open, double close);

}  // namespace versor
