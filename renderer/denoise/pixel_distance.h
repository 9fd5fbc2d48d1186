// One channel of the non-local-means distance between two pixels (patch_distance.h has the
// formula and its sources), shared by the spatial patches and the temporal denoiser's
// comparison of a pixel with its place in the neighbouring frames, so that both weigh a
// difference in units of noise alike.
#pragma once

#include <algorithm>

namespace versor {

/// The cap on one pixel pair's distance (NFOR's), so that one outlier cannot push a patch's
/// distance, and its weight exp(-distance / k^2), past every other difference.
inline constexpr float kMaxPixelDistance = 10000.0f;

/// One channel's d for guide values gp, gq and variances vp, vq. Branch-free: every lane divides
/// (where vp + vq = 0 into an infinity or a NaN, then discarded: floating-point exceptions do
/// not trap), so that a loop over it vectorises.
inline float channelDistance(float gp, float gq, float vp, float vq) {
    const float difference = gp - gq;
    const float excess = difference * difference - (vp + std::min(vp, vq));
    const float noise = vp + vq;
    const float quotient = std::min(excess / noise, kMaxPixelDistance);
    const float noiseFree = excess > 0.0f ? kMaxPixelDistance : 0.0f;
    return noise > 0.0f ? quotient : noiseFree;
}

}  // namespace versor
