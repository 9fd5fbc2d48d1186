// Expanding a spin into equally spaced slerp keys, each computed from its own angle.
#include "renderer/animation/spin.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace versor {

std::vector<RotationKey> spinKeys(const Spin& spin, const Quaternion& base) {
    if (!isFinite(spin.axis) || (spin.axis.x == 0 && spin.axis.y == 0 && spin.axis.z == 0))
        throw std::invalid_argument(fmt::format("spinKeys: expected a finite non-zero axis, found ({}, {}, {})",
                                                spin.axis.x, spin.axis.y, spin.axis.z));
    if (!std::isfinite(spin.degrees))
        throw std::invalid_argument(fmt::format("spinKeys: expected a finite angle, found {}", spin.degrees));
    if (!std::isfinite(spin.startFrame) || !std::isfinite(spin.endFrame))
        throw std::invalid_argument(
            fmt::format("spinKeys: expected finite frames, found {} to {}", spin.startFrame, spin.endFrame));
    if (spin.loop ? spin.endFrame < spin.startFrame : spin.endFrame <= spin.startFrame)
        throw std::invalid_argument(fmt::format("spinKeys: expected an end frame {} the start frame {}, found {}",
                                                spin.loop ? "at or after" : "after", spin.startFrame, spin.endFrame));
    if (!isFinite(base) || !(std::abs(lengthSquared(base) - 1.0) <= 1e-9))
        throw std::invalid_argument(fmt::format("spinKeys: expected a unit base rotation, found {}", toString(base)));

    const double segments = std::abs(spin.degrees) / kMaxSpinKeyDegrees;
    if (!(segments <= double(kMaxSpinSegments)))
        throw std::invalid_argument(fmt::format("spinKeys: expected at most {} degrees, found {} ({} keys)",
                                                kMaxSpinSegments * kMaxSpinKeyDegrees, spin.degrees,
                                                std::ceil(segments) + 1));
    const int n = std::max(1, static_cast<int>(std::ceil(segments)));
    // With loop the turn completes one frame after the last, so the frame after it would
    // repeat the first (see spin.h).
    const double endOfTurn = spin.loop ? spin.endFrame + 1.0 : spin.endFrame;
    const double span = endOfTurn - spin.startFrame;

    std::vector<RotationKey> keys;
    keys.reserve(static_cast<std::size_t>(n) + 1);
    for (int k = 0; k <= n; ++k) {
        // Each key from its own k, not by accumulating a step, so no rounding builds up over
        // many turns; the last key is the whole turn and frame exactly.
        const double frame = k == n ? endOfTurn : spin.startFrame + span * k / n;
        const double degrees = k == n ? spin.degrees : spin.degrees * k / n;
        if (k > 0 && !(keys.back().frame < frame))
            throw std::invalid_argument(
                fmt::format("spinKeys: {} degrees over frames {} to {} is too fast to key: keys "
                            "{} and {} fall on the same frame {}",
                            spin.degrees, spin.startFrame, endOfTurn, k - 1, k, frame));
        keys.push_back({frame, quaternionFromAxisAngleDegrees(spin.axis, degrees) * base, std::nullopt});
    }
    return keys;
}

}  // namespace versor
