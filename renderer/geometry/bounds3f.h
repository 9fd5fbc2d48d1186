// Axis-aligned bounding boxes in single precision, for meshes and for the scene's extent.
#pragma once

#include <algorithm>
#include <limits>

#include "renderer/math/vec3.h"

namespace versor {

/// The box [lower, upper]; the default box is empty (lower > upper), so growing it by the
/// first point makes it exactly that point.
struct Bounds3f {
    /// The minimum corner.
    Vec3f lower{std::numeric_limits<float>::infinity(), std::numeric_limits<float>::infinity(),
                std::numeric_limits<float>::infinity()};
    /// The maximum corner.
    Vec3f upper{-std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                -std::numeric_limits<float>::infinity()};

    /// True while no point has been added.
    bool isEmpty() const { return lower.x > upper.x || lower.y > upper.y || lower.z > upper.z; }

    /// Grows the box to contain p.
    void expand(const Vec3f& p) {
        lower = {std::min(lower.x, p.x), std::min(lower.y, p.y), std::min(lower.z, p.z)};
        upper = {std::max(upper.x, p.x), std::max(upper.y, p.y), std::max(upper.z, p.z)};
    }

    /// upper - lower (meaningless for an empty box).
    Vec3f extent() const { return upper - lower; }
};

}  // namespace versor
