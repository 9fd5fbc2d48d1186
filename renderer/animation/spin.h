// Turntables: a spin of any number of turns about a fixed axis, expanded into slerp keys. A
// single slerp cannot express it (the rotations for 0 and 360 degrees are one rotation, and
// slerp never turns more than 180 degrees between two keys), so the spin is cut into equal
// segments of at most kMaxSpinKeyDegrees, over which slerp turns at exactly the spin's speed.
#pragma once

#include <vector>

#include "renderer/animation/rotation_track.h"
#include "renderer/math/quaternion.h"
#include "renderer/math/vec3.h"

namespace versor {

/// The widest turn between two keys of an expanded spin: well under 180 so the short arc is
/// unambiguous even after rounding.
inline constexpr double kMaxSpinKeyDegrees = 120.0;

/// The most segments spinKeys cuts a spin into: 12 million degrees (33,333 turns). A longer
/// spin is surely a typo, and its keys would take megabytes.
inline constexpr int kMaxSpinSegments = 100000;

/// The largest spin, in degrees either way: kMaxSpinSegments segments of kMaxSpinKeyDegrees.
inline constexpr double kMaxSpinDegrees = kMaxSpinSegments * kMaxSpinKeyDegrees;

/// A turn by `degrees` (any sign, any size; 360 per turn) about `axis` (world space, through
/// the object's origin, right-handed), after the object's base rotation.
///
/// The loop rule: with `loop` (the default), the turn is complete at endFrame + 1, not at
/// endFrame, so frames startFrame..endFrame show `degrees` in equal steps and the frame after
/// the last would repeat the first: a looping turntable has no doubled image at its seam.
/// Without `loop`, the turn is complete exactly at endFrame.
struct Spin {
    Vec3 axis{0, 1, 0};
    double degrees = 360.0;
    double startFrame = 0;
    double endFrame = 0;
    bool loop = true;
};

/// The keys of `spin` applied after `base`: the rotation at frame f is
/// qAxis(degrees * s(f)) * base, s going linearly from 0 at startFrame to 1 when the turn is
/// complete; consecutive keys are equally spaced and at most kMaxSpinKeyDegrees apart. A zero
/// axis, non-finite numbers or endFrame < startFrame (endFrame <= startFrame without loop) is
/// a std::invalid_argument (the loader reports them first, with their place in the file), as
/// are a non-unit base, more than kMaxSpinSegments segments, and a spin so fast over so short a
/// span that two keys round to the same frame. The keys are n + 1 with
/// n = max(1, ceil(|degrees| / kMaxSpinKeyDegrees)); key k is at startFrame + k span / n
/// (span = endFrame + 1 - startFrame with loop, endFrame - startFrame without) and is
/// qAxis(degrees k / n) * base, each computed from k alone; the last is exactly the whole turn
/// at exactly the end of the span.
std::vector<RotationKey> spinKeys(const Spin& spin, const Quaternion& base);

}  // namespace versor
