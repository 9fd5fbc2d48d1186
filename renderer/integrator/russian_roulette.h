// Russian roulette, written once for one lane and eight: from its start depth on, a path keeps
// going with probability equal to its throughput's largest channel (at most 1) and is reweighted
// by the inverse, so the estimate stays unbiased while paths that carry little end early.
#pragma once

#include "renderer/math/lanes.h"
#include "renderer/math/vec3.h"

namespace versor {

/// The probability that a path with `throughput` survives the roulette.
template <typename F>
F rouletteSurvival(const Vector3<F>& throughput) {
    return minimum(splat<F>(1.0f), maximum(maximum(throughput.x, throughput.y), throughput.z));
}

}  // namespace versor
