// Spawning rays from a surface without hitting it again. Chosen method: Waechter and Binder,
// "A Fast and Robust Method for Avoiding Self-Intersection" (Ray Tracing Gems, 2019, ch. 6): push
// the hit point off the surface along the geometric normal by a fixed number of float ulps of
// each coordinate (so the push grows with the coordinate's magnitude, like its rounding error),
// or by a fixed tiny distance for coordinates near zero, where ulps vanish. The new ray then
// starts at t = 0.
//
// It assumes the hit point came from barycentric interpolation (Hit::position does), whose error
// is a few ulps; origin + t * direction can be off by far more. pbrt's per-point error bounds are
// tighter but would have to be carried through the instance transforms; this needs nothing but
// the point and the normal. Scale: the fixed push near the origin is 1/65536 along the normal,
// fine for scenes in metres; geometry thinner than that near the origin can be skipped.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

#include "renderer/geometry/hit.h"
#include "renderer/geometry/ray.h"
#include "renderer/math/vec3.h"

namespace versor {

namespace ray_offset_detail {

// The paper's constants: below kOrigin, offset by kFloatScale * n; above, by kIntScale * n ulps.
inline constexpr float kOrigin = 1.0f / 32.0f;
inline constexpr float kFloatScale = 1.0f / 65536.0f;
inline constexpr float kIntScale = 256.0f;

inline float offsetCoordinate(float p, float n) {
    if (std::abs(p) < kOrigin) return p + kFloatScale * n;
    // Moving the bit pattern away from zero grows |p| by ulps; towards zero shrinks it.
    const auto ulps = static_cast<std::int32_t>(kIntScale * n);
    const std::int32_t bits = std::bit_cast<std::int32_t>(p);
    return std::bit_cast<float>(bits + (p < 0 ? -ulps : ulps));
}

}  // namespace ray_offset_detail

/// The origin for a ray leaving a surface at p (with unit geometric normal ng) in `direction`:
/// p pushed off the surface to the side `direction` points to (ng flipped if dot(direction, ng)
/// < 0, e.g. for transmission).
inline Vec3f offsetRayOrigin(const Vec3f& p, const Vec3f& ng, const Vec3f& direction) {
    using namespace ray_offset_detail;
    const Vec3f n = dot(direction, ng) < 0.0f ? -ng : ng;
    return {offsetCoordinate(p.x, n.x), offsetCoordinate(p.y, n.y), offsetCoordinate(p.z, n.z)};
}

/// A ray leaving the hit point in `direction`, to be traced from t = 0.
inline Ray spawnRay(const Hit& hit, const Vec3f& direction) {
    return {offsetRayOrigin(hit.position, hit.geometricNormal, direction), direction};
}

}  // namespace versor
