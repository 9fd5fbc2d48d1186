// Fresnel reflectance: the exact unpolarized form for dielectrics and Schlick's approximation
// for the colour-as-F0 conductors.
#pragma once

#include <algorithm>
#include <cmath>

#include "renderer/math/rgb.h"

namespace versor {

/// Reflectance and the refracted cosine at a dielectric interface.
struct DielectricFresnel {
    /// Fraction of unpolarized light reflected, in [0, 1]; 1 under total internal reflection.
    float reflectance = 1.0f;
    /// cos theta_t of the refracted direction (>= 0); 0 under total internal reflection.
    float cosThetaT = 0.0f;
};

/// Exact unpolarized Fresnel reflectance for light arriving at angle acos(cosThetaI) on the side
/// of index n_i, with eta = n_t / n_i the relative index of the other side:
///   r_par = (eta cos_i - cos_t) / (eta cos_i + cos_t),  r_perp = (cos_i - eta cos_t) / (cos_i + eta cos_t),
///   F = (r_par^2 + r_perp^2) / 2, with Snell's law sin_t = sin_i / eta.
/// eta == 1 is exactly transparent (F = 0, cos_t = cos_i), so index-matched surfaces vanish.
inline DielectricFresnel dielectricFresnel(float cosThetaI, float eta) {
    const float cosI = std::clamp(cosThetaI, 0.0f, 1.0f);
    if (eta == 1.0f) return {0.0f, cosI};
    const float sin2T = (1.0f - cosI * cosI) / (eta * eta);
    if (sin2T >= 1.0f) return {1.0f, 0.0f};
    // Both denominators are positive here: cos_i and cos_t vanish together only when eta == 1.
    const float cosT = std::sqrt(1.0f - sin2T);
    const float rPar = (eta * cosI - cosT) / (eta * cosI + cosT);
    const float rPerp = (cosI - eta * cosT) / (cosI + eta * cosT);
    return {0.5f * (rPar * rPar + rPerp * rPerp), cosT};
}

/// Schlick's approximation F0 + (1 - F0)(1 - cos)^5, per colour channel, for conductors given by
/// their colour at normal incidence.
inline Rgb fresnelSchlick(const Rgb& f0, float cosTheta) {
    const float m = 1.0f - std::clamp(cosTheta, 0.0f, 1.0f);
    const float m5 = (m * m) * (m * m) * m;
    return f0 + (Rgb{1.0f, 1.0f, 1.0f} - f0) * m5;
}

}  // namespace versor
