// Veach's power heuristic, written once for one lane and eight.
#pragma once

#include <limits>

#include "renderer/math/lanes.h"

namespace versor {

/// The power heuristic (beta = 2) weight of the strategy with density `a` against one with `b`:
/// 1 where a is so large that its square overflows, 0 where both are 0.
template <typename F>
F powerHeuristic(F a, F b) {
    const F a2 = a * a, b2 = b * b;
    return select(a2 == std::numeric_limits<float>::infinity(), splat<F>(1.0f),
                  select(a2 + b2 > 0.0f, a2 / (a2 + b2), F{}));
}

}  // namespace versor
