// Warps from the unit square [0,1)^2 to the domains the renderer samples, each paired with its
// density so that sampling and evaluating agree by construction. Directions are in a local frame
// whose normal is +z (see renderer/math/frame.h). The warps the shading uses are written once over
// the float lane type (renderer/math/lanes.h), for one path and for eight.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

#include "renderer/math/lanes.h"
#include "renderer/math/vec2.h"
#include "renderer/math/vec3.h"

namespace versor {

inline constexpr float kPi = std::numbers::pi_v<float>;
inline constexpr float kInvPi = std::numbers::inv_pi_v<float>;

namespace warp_detail {

/// sin and cos of t for |t| <= pi/4 by the minimax polynomials of Cephes' sinf/cosf (within
/// about 1 ulp there): the warps only need that range, and libm's sincosf is a call with a
/// range reduction the samplers never need.
template <typename F>
struct SinCos {
    F sin, cos;
};

template <typename F>
SinCos<F> sinCosQuarterPi(F t) {
    const F z = t * t;
    const F s = ((-1.9515295891e-4f * z + 8.3321608736e-3f) * z - 1.6666654611e-1f) * z * t + t;
    const F c =
        ((2.443315711809948e-5f * z - 1.388731625493765e-3f) * z + 4.166664568298827e-2f) * z * z - 0.5f * z + 1.0f;
    return {s, c};
}

}  // namespace warp_detail

/// Uniform point on the unit disk by Shirley and Chiu's concentric map, which keeps strata
/// compact (low-discrepancy points stay well spread).
template <typename F>
VERSOR_LANE_INLINE Vector2<F> sampleUniformDiskConcentric(const Vector2<F>& u) {
    const F ox = 2.0f * u.x - 1.0f, oy = 2.0f * u.y - 1.0f;
    // The angle is (pi/4)(oy/ox) in the wedges around the x axis and pi/2 - (pi/4)(ox/oy)
    // around y; cos and sin of the latter are sin and cos of (pi/4)(ox/oy), within [-pi/4, pi/4].
    // Selects, not a branch: a random u picks the wedge.
    const MaskOf<F> centre = (ox == 0.0f) & (oy == 0.0f);
    const MaskOf<F> xWedge = absolute(ox) > absolute(oy);
    const F r = blend(xWedge, ox, oy), other = blend(xWedge, oy, ox);
    const warp_detail::SinCos<F> a = warp_detail::sinCosQuarterPi((kPi / 4.0f) * (other / r));
    return {select(centre, F{}, r * blend(xWedge, a.cos, a.sin)), select(centre, F{}, r * blend(xWedge, a.sin, a.cos))};
}

/// Cosine-weighted direction on the +z hemisphere (Malley's method); density cosThetaPdf.
template <typename F>
VERSOR_LANE_INLINE Vector3<F> sampleCosineHemisphere(const Vector2<F>& u) {
    const Vector2<F> d = sampleUniformDiskConcentric(u);
    const F z = squareRoot(maximum(F{}, 1.0f - d.x * d.x - d.y * d.y));
    return {d.x, d.y, z};
}

/// Solid-angle density of sampleCosineHemisphere at a direction whose z component is cosTheta.
template <typename F>
F cosineHemispherePdf(F cosTheta) {
    return maximum(F{}, cosTheta) * kInvPi;
}

/// Uniform direction on the unit sphere; density uniformSpherePdf().
inline Vec3f sampleUniformSphere(const Vec2f& u) {
    const float z = 1.0f - 2.0f * u.x;
    const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
    const float phi = 2.0f * kPi * u.y;
    return {r * std::cos(phi), r * std::sin(phi), z};
}

inline constexpr float uniformSpherePdf() { return 1.0f / (4.0f * kPi); }

/// Uniform barycentrics (b0, b1) on a triangle, b2 = 1 - b0 - b1, by Heitz's low-distortion
/// map ("A Low-Distortion Map Between Triangle and Square", 2019).
/// The map halves the smaller coordinate and takes that half off the larger. Both are u minus
/// half the smaller coordinate (exactly: m - m/2 is m/2 in floating point), which needs no
/// branch on u.x < u.y, a branch a random u mispredicts half the time.
template <typename F>
Vector2<F> sampleUniformTriangle(const Vector2<F>& u) {
    const F halfSmaller = minimum(u.x, u.y) / 2.0f;
    return {u.x - halfSmaller, u.y - halfSmaller};
}

}  // namespace versor
