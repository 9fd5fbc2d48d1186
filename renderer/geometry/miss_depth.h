// What a camera ray that hit nothing reports as its distance. Here, below both the integrator
// that traces the ray and the film that records its depth, so neither includes the other.
#pragma once

#include <limits>

namespace versor {

/// The depth of a camera ray that hit nothing.
inline constexpr float kFilmMissDepth = std::numeric_limits<float>::infinity();

}  // namespace versor
