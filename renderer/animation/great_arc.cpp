// GreatArcMeter: the segment and fraction as RotationTrack::at finds them, the slerp of the
// segment's keys at that fraction, and the angles from it to the track's and an Euler blend's
// rotation.
#include "renderer/animation/great_arc.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>
#include <stdexcept>
#include <utility>
#include <vector>

#include "renderer/animation/key_segment.h"
#include "renderer/core/error.h"

namespace versor {
namespace {

RotationTrack eulerBlendOf(const RotationTrack& track) {
    const std::span<const RotationKey> keys = track.keys();
    return RotationTrack(std::vector<RotationKey>(keys.begin(), keys.end()), RotationInterpolation::Euler,
                         RotationPath::Shortest, track.eulerSequence());
}

}  // namespace

GreatArcMeter::GreatArcMeter(const RotationTrack& track) : m_track(track), m_eulerBlend(eulerBlendOf(track)) {
    if (track.keys().size() < 2)
        throw std::invalid_argument(
            fmt::format("GreatArcMeter: expected a track of at least two keys, found {}", track.keys().size()));
}

GreatArcPosition GreatArcMeter::at(double frame) const {
    if (!std::isfinite(frame))
        throw MathError(fmt::format("GreatArcMeter::at: expected a finite frame, found {}", frame));
    const std::span<const RotationKey> keys = m_track.keys();
    // Found as RotationTrack::at finds it, so a slerp track's rotation is the reference bit for bit.
    const auto [segment, fraction] = keySegmentAt(keys, frame);
    const Quaternion& a = keys[segment].rotation;
    const Quaternion& b = keys[segment + 1].rotation;
    const double shortArc = angularDistance(a, b);
    // The long way round from a to b turns by the rest of a full turn.
    const double arc = m_track.path() == RotationPath::Long ? 2.0 * std::numbers::pi - shortArc : shortArc;
    const Quaternion onArc = slerp(a, b, fraction, m_track.path());
    const Quaternion rotation = m_track.at(frame);
    return {segment,
            fraction,
            arc,
            angularDistance(a, rotation),
            angularDistance(onArc, rotation),
            angularDistance(onArc, m_eulerBlend.at(frame))};
}

}  // namespace versor
