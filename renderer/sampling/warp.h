// Warps from the unit square [0,1)^2 to the domains the renderer samples, each paired with its
// density so that sampling and evaluating agree by construction. Directions are in a local frame
// whose normal is +z (see renderer/math/frame.h).
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

#include "renderer/math/vec2.h"
#include "renderer/math/vec3.h"

namespace versor {

inline constexpr float kPi = std::numbers::pi_v<float>;
inline constexpr float kInvPi = std::numbers::inv_pi_v<float>;

/// Uniform point on the unit disk by Shirley and Chiu's concentric map, which keeps strata
/// compact (low-discrepancy points stay well spread).
inline Vec2f sampleUniformDiskConcentric(const Vec2f& u) {
    const float ox = 2.0f * u.x - 1.0f, oy = 2.0f * u.y - 1.0f;
    if (ox == 0.0f && oy == 0.0f) return {0.0f, 0.0f};
    float r, theta;
    if (std::abs(ox) > std::abs(oy)) {
        r = ox;
        theta = (kPi / 4.0f) * (oy / ox);
    } else {
        r = oy;
        theta = kPi / 2.0f - (kPi / 4.0f) * (ox / oy);
    }
    return {r * std::cos(theta), r * std::sin(theta)};
}

/// Cosine-weighted direction on the +z hemisphere (Malley's method); density cosThetaPdf.
inline Vec3f sampleCosineHemisphere(const Vec2f& u) {
    const Vec2f d = sampleUniformDiskConcentric(u);
    const float z = std::sqrt(std::max(0.0f, 1.0f - d.x * d.x - d.y * d.y));
    return {d.x, d.y, z};
}

/// Solid-angle density of sampleCosineHemisphere at a direction whose z component is cosTheta.
inline float cosineHemispherePdf(float cosTheta) { return std::max(0.0f, cosTheta) * kInvPi; }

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
inline Vec2f sampleUniformTriangle(const Vec2f& u) {
    float b0, b1;
    if (u.x < u.y) {
        b0 = u.x / 2.0f;
        b1 = u.y - b0;
    } else {
        b1 = u.y / 2.0f;
        b0 = u.x - b1;
    }
    return {b0, b1};
}

}  // namespace versor
