// The importance estimates of a scene's triangle lights (LightBounds::importance, Kind::Area),
// four lights at a time in SIMD lanes. Local light selection asks every light at every shading
// point; on the turntable that was 14% of a frame's time, one light after another. Each lane
// performs exactly the operations of LightBounds::importance, in its order (IEEE arithmetic and
// square roots are the same in a lane as alone, and the build contracts no multiply-adds), so
// the weights are the same to the bit.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "renderer/lights/light_bounds.h"
#include "renderer/math/vec3.h"

namespace versor {

class AreaBoundsLanes {
public:
    /// Appends a triangle light's bounds (LightBounds::area).
    void add(const LightBounds& areaLight);
    /// The lights added.
    std::size_t size() const { return m_count; }
    /// LightBounds::importance(p, n) of every light added, in order, written to out[0, size()).
    void importance(const Vec3f& p, const Vec3f& n, float* out) const;

    /// Four float lanes (GCC vector extensions: SSE on x86-64, plain code elsewhere).
    using Float4 = float __attribute__((vector_size(16)));
    /// Four lane masks: -1 where true, 0 where false.
    using Mask4 = std::int32_t __attribute__((vector_size(16)));

private:
    // Four lights, structure of arrays. Lanes past the last light repeat it.
    struct Group {
        Float4 centerX, centerY, centerZ;
        Float4 directionX, directionY, directionZ;
        Float4 p0X, p0Y, p0Z, p1X, p1Y, p1Z, p2X, p2Y, p2Z;
        Float4 radiusSquared, scale;
        Mask4 twoSided;
    };
    static void setLane(Group& group, int lane, const LightBounds& light);

    std::vector<Group> m_groups;
    std::size_t m_count = 0;
};

}  // namespace versor
