// Spawning rays from a surface without hitting it again. Chosen method: Waechter and Binder,
// "A Fast and Robust Method for Avoiding Self-Intersection" (Ray Tracing Gems, 2019, ch. 6): push
// the hit point off the surface along the geometric normal by a fixed number of float ulps of
// each coordinate (so the push grows with the coordinate's magnitude, like its rounding error),
// or, for a coordinate much smaller than the numbers it was computed from, by a fixed fraction
// of those numbers' magnitude. The new ray then starts at t = 0.
//
// It assumes the hit point came from barycentric interpolation (Hit::position does), whose error
// is a few ulps of the coordinates it was computed from; origin + t * direction can be off by
// far more. The paper's near-zero rule pushes by the absolute length 1/65536 wherever a
// coordinate is below 1/32: right for geometry about one unit across, far too much for a model
// in millimetres given in metres (scaled by 1e-3, a box 2 mm across rendered visibly darker) and too
// little for a kilometre-sized one. Here both thresholds are scaled by Hit::coordinateScale, an
// upper bound on the magnitudes the point was computed from, so the push follows the scene's unit
// and the offsets are exactly the paper's where that bound is 1. pbrt-v4's per-point error
// bounds would be tighter still, but would have to be carried through every transform.
#pragma once

#include "renderer/geometry/hit.h"
#include "renderer/geometry/ray.h"
#include "renderer/math/lanes.h"
#include "renderer/math/vec3.h"

namespace versor {

namespace ray_offset_detail {

// The paper's constants, for coordinates computed from numbers of magnitude `scale`: below
// scale * kOrigin, offset by scale * kFloatScale * n; above, by kIntScale * n ulps. Both products
// with `scale` are by powers of two, so they are exact.
inline constexpr float kOrigin = 1.0f / 32.0f;
inline constexpr float kFloatScale = 1.0f / 65536.0f;
inline constexpr float kIntScale = 256.0f;

template <typename F>
F offsetCoordinate(F p, F n, F scale) {
    // Moving the bit pattern away from zero grows |p| by ulps; towards zero shrinks it. In
    // unsigned arithmetic, which wraps where a signed sum could overflow.
    const IntOf<F> ulps = truncateToInt(kIntScale * n);
    const F byUlps = floatFromBits(bitsOf(p) + UIntOf<F>(select(p < 0.0f, -ulps, ulps)));
    return select(absolute(p) < scale * kOrigin, p + (scale * kFloatScale) * n, byUlps);
}

}  // namespace ray_offset_detail

/// The origin for a ray leaving a surface at p (with unit geometric normal ng) in `direction`:
/// p pushed off the surface to the side `direction` points to (ng flipped if dot(direction, ng)
/// < 0, e.g. for transmission). coordinateScale bounds the magnitudes p was computed from
/// (Hit::coordinateScale). Written once for one lane (F = float) and eight.
template <typename F>
VERSOR_LANE_INLINE Vector3<F> offsetRayOrigin(const Vector3<F>& p, const Vector3<F>& ng, const Vector3<F>& direction,
                                              F coordinateScale) {
    using ray_offset_detail::offsetCoordinate;
    const Vector3<F> n = select(dot(direction, ng) < 0.0f, -ng, ng);
    return {offsetCoordinate(p.x, n.x, coordinateScale), offsetCoordinate(p.y, n.y, coordinateScale),
            offsetCoordinate(p.z, n.z, coordinateScale)};
}

/// Shadow rays stop this fraction of their length short of their target (pbrt's ShadowEpsilon),
/// so that a target point not quite on its surface after rounding is not hidden by it.
inline constexpr float kShadowRayShortening = 1e-4f;

/// The end of a shadow ray towards lightPoint, arriving from direction -wi: the point pushed off
/// the light's surface (normal lightNormal, coordinate bound lightCoordinateScale) to the side
/// the ray comes from, as the ray's origin is pushed off the receiver (pbrt-v4's SpawnRayTo
/// offsets both ends). A zero normal (no surface there) leaves the point as it is. The shadow
/// ray runs from its origin along target - origin, t in [0, 1 - kShadowRayShortening]: it ends
/// on the receiver's side of the light's surface however far the origin was pushed.
template <typename F>
VERSOR_LANE_INLINE Vector3<F> shadowRayTarget(const Vector3<F>& lightPoint, const Vector3<F>& lightNormal,
                                              const Vector3<F>& wi, F lightCoordinateScale) {
    return offsetRayOrigin(lightPoint, lightNormal, -wi, lightCoordinateScale);
}

/// A ray leaving the hit point in `direction`, to be traced from t = 0.
inline Ray spawnRay(const Hit& hit, const Vec3f& direction) {
    return {offsetRayOrigin(hit.position, hit.geometricNormal, direction, hit.coordinateScale), direction};
}

}  // namespace versor
