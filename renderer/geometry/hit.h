// What a ray query returns to the integrator: the surface point, its frame and its ids, all in
// world space. Nothing in it refers to Embree.
#pragma once

#include <cstdint>

#include "renderer/math/vec2.h"
#include "renderer/math/vec3.h"

namespace versor {

/// Names a prototype (one mesh, one BVH) within its InstancedScene; dense from 0.
enum class PrototypeId : std::uint32_t {};

/// Names an instance (a prototype placed by a transform) within its InstancedScene; dense from 0
/// and stable: it is also the instance's Embree geometry ID.
enum class InstanceId : std::uint32_t {};

/// The closest intersection of a ray with an InstancedScene.
struct Hit {
    /// Ray parameter of the hit, in units of the ray direction's length.
    float t = 0;
    /// World position, interpolated from the triangle's vertices with the hit barycentrics:
    /// within a few ulps of its coordinates (far more accurate than origin + t * direction),
    /// which offsetRayOrigin relies on. A static instance of a small prototype interpolates its
    /// world vertices (transformed in double and rounded once) in float; any other object's
    /// object-space point is interpolated and transformed in double, a moving instance's by
    /// Embree's own interpolated matrix at the ray's time, so the point lies on the triangle
    /// Embree hit.
    Vec3f position;
    /// An upper bound on the magnitudes of the numbers `position` was computed from: |T| + |L| |v|
    /// (max norms) for the instance's translation T and linear part L and the triangle's
    /// object-space vertices v, which also bounds its world vertices. The position's rounding
    /// error, and that of Embree's ray in the object's space, is a few ulps of it; a coordinate
    /// near zero can be off by that much, which offsetRayOrigin must clear. It scales with the
    /// scene's unit.
    float coordinateScale = 0;
    /// Unit world normal of the triangle's plane, on the side its object-space winding calls
    /// front ((p1 - p0) x (p2 - p0) transformed by the inverse transpose). Not turned towards the
    /// ray: dot(direction, geometricNormal) < 0 means the ray hit the front face. A mirroring
    /// transform keeps it on the outside of a closed mesh.
    Vec3f geometricNormal;
    /// Unit world shading normal: the interpolated vertex normals transformed by the inverse
    /// transpose, or geometricNormal when the mesh has none, when they interpolate to zero, or
    /// when the triangle's three are equal and along its face within 1e-6 radians (a flat face:
    /// TriangleRecord::shadesFlat). Flipped if needed into geometricNormal's hemisphere, so
    /// dot(shadingNormal, geometricNormal) >= 0.
    Vec3f shadingNormal;
    /// Barycentric coordinates of the hit: position = (1 - b1 - b2) p0 + b1 p1 + b2 p2. Texture
    /// coordinates come from them on request (InstancedScene::textureCoordinates): most
    /// materials read none.
    Vec2f barycentrics;
    /// The instance hit.
    InstanceId instance{};
    /// The prototype that instance places.
    PrototypeId prototype{};
    /// Index of the triangle within the prototype's mesh.
    std::uint32_t primitive = 0;
    /// The triangle's material slot within the prototype's mesh.
    std::uint32_t materialSlot = 0;
};

}  // namespace versor
