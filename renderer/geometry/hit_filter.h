// Surfaces a ray may pass through where it meets them: alpha-masked leaves, stochastically
// transparent (blended) surfaces, the back faces of single-sided materials. The geometry module
// knows none of that; it asks a HitFilter about every candidate hit on the prototypes given
// one, inside Embree's traversal (an intersection and an occlusion filter function on their
// triangle geometry), so a refused hit is as if the triangle were not there and the traversal
// goes on to what lies behind it. Prototypes without a filter have no filter function: opaque
// scenes pay nothing.
#pragma once

#include <cstdint>

#include "renderer/geometry/hit.h"
#include "renderer/math/vec2.h"

namespace versor {

/// Who a ray is, for surfaces that let rays through by chance: a filter that decides by a hash
/// of this key and the triangle (not by a shared random generator) decides the same each time
/// the same ray meets the same triangle (Embree may test a triangle more than once: spatial
/// splits), whatever the thread, so images stay bit-identical at any thread count. Rays that
/// must decide independently must differ in some field or in their kind (a closest-hit query or
/// a shadow ray: CandidateHit::shadowRay). The path tracer keys every ray of a path by its pixel
/// (PixelSampler::pixelKey), its sample index, and its segment: the index of the path vertex
/// the ray leaves, 0 for the camera ray, d + 1 for the bounce and the shadow ray from shading
/// point d (0: the camera ray's hit).
struct RayKey {
    std::uint64_t pixel = 0;
    std::uint32_t sample = 0;
    std::uint32_t segment = 0;
};

/// A hit Embree found, before it counts.
struct CandidateHit {
    InstanceId instance{};
    /// Index of the triangle within the instance's prototype mesh.
    std::uint32_t primitive = 0;
    /// The triangle's material slot, as Hit::materialSlot.
    std::uint32_t materialSlot = 0;
    /// As Hit::barycentrics.
    Vec2f barycentrics;
    /// The ray meets the triangle's back face: dot(direction, geometric normal) > 0 for the normal
    /// Hit::geometricNormal would have (the side of its object-space winding, whatever the
    /// transform).
    bool backFace = false;
    /// The ray is an occlusion query's (InstancedScene::occluded): a shadow ray.
    bool shadowRay = false;
    RayKey key;
};

/// Decides which candidate hits count. Called from Embree's traversal on any thread, so it must
/// be thread-safe, must not throw and should be quick; it must decide the same each time for the
/// same candidate (see RayKey).
class HitFilter {
public:
    /// True if the candidate is a hit; false lets the ray through.
    virtual bool keeps(const CandidateHit& candidate) const noexcept = 0;

protected:
    ~HitFilter() = default;
};

}  // namespace versor
