// precisionBitsAcross: see the header.
#include "renderer/scene/object_precision.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace versor {

double precisionBitsAcross(const Bounds3f& objectBounds, const Mat4& worldFromObject) {
    Vec3 lower{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
               std::numeric_limits<double>::infinity()};
    Vec3 upper = -lower;
    for (int corner = 0; corner < 8; ++corner) {
        const Vec3 p{corner & 1 ? objectBounds.upper.x : objectBounds.lower.x,
                     corner & 2 ? objectBounds.upper.y : objectBounds.lower.y,
                     corner & 4 ? objectBounds.upper.z : objectBounds.lower.z};
        const Vec3 w = transformPoint(worldFromObject, p);
        lower = {std::min(lower.x, w.x), std::min(lower.y, w.y), std::min(lower.z, w.z)};
        upper = {std::max(upper.x, w.x), std::max(upper.y, w.y), std::max(upper.z, w.z)};
    }
    const double size = std::max({upper.x - lower.x, upper.y - lower.y, upper.z - lower.z});
    const double magnitude = std::max({std::abs(lower.x), std::abs(lower.y), std::abs(lower.z), std::abs(upper.x),
                                       std::abs(upper.y), std::abs(upper.z)});
    const float m = float(magnitude);
    const double spacing = double(std::nextafter(m, std::numeric_limits<float>::infinity())) - double(m);
    if (!(spacing > 0.0)) return std::numeric_limits<double>::infinity();
    return std::log2(size / spacing);
}

}  // namespace versor
