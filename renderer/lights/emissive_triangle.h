// The renderer's description of one emissive world-space triangle for one frame.
#pragma once

#include <cstdint>

#include "renderer/math/rgb.h"
#include "renderer/math/vec3.h"

namespace versor {

/// One triangle of an object with an emissive material, in world space at the current frame.
/// It emits `radiance` uniformly (a Lambertian emitter) from the side its geometric normal
/// (p1 - p0) x (p2 - p0) points to, or from both sides if twoSided.
struct EmissiveTriangle {
    /// World-space vertices; their order fixes the emitting side.
    Vec3f p0, p1, p2;
    /// Emitted radiance, W/(m^2 sr) per channel, linear Rec.709.
    Rgb radiance;
    /// Emits from both sides when true.
    bool twoSided = false;
    /// The Embree instance id and primitive id of the triangle, as a ray hit reports them.
    std::uint32_t instanceId = 0;
    std::uint32_t primitiveId = 0;
};

}  // namespace versor
