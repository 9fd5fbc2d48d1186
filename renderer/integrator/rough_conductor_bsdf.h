// A metal: GGX microfacet reflection with height-correlated Smith shadowing, sampled by visible
// normals, coloured by Schlick's Fresnel from its reflectance at normal incidence.
#pragma once

#include <optional>

#include "renderer/integrator/bsdf_sample.h"
#include "renderer/integrator/ggx_distribution.h"
#include "renderer/math/rgb.h"
#include "renderer/math/vec2.h"
#include "renderer/math/vec3.h"

namespace versor {

/// Microfacet conductor f = F(wo.h) D(h) G2(wo, wi) / (4 |cos theta_o| |cos theta_i|).
///
/// - Colour is F0, the reflectance at normal incidence; F is Schlick's approximation
///   F0 + (1 - F0)(1 - wo.h)^5 (no complex index of refraction, tinted highlights at grazing
///   angles tend to white as real metals do).
/// - User roughness r in [0, 1] maps to GGX alpha = r^2, which makes r perceptually linear
///   (Burley 2012). r == 0 exactly is a perfect mirror (a delta lobe: exact, and the only
///   noise-free choice); for r > 0, alpha is clamped to at least kMinAlpha = 1e-4 (r ~ 0.01),
///   which keeps D <= 1 / (pi alpha^2) ~ 3e7 and the pdf well inside float range.
/// - Two-sided like DiffuseBsdf: reflects into wo's hemisphere.
/// - Single scattering only: energy that would bounce between microfacets is lost, up to ~40%
///   at r = 1 and grazing wo (the directional albedo with F0 = 1 is <= 1, not 1).
class RoughConductorBsdf {
public:
    /// Smallest GGX alpha used for r > 0.
    static constexpr float kMinAlpha = 1e-4f;

    /// f0's channels are clamped to [0, 1] (NaN becomes 0) and roughness to [0, 1] (NaN becomes
    /// 1), so construction never fails and can run per shading point.
    RoughConductorBsdf(const Rgb& f0, float roughness);

    /// For scene loading: throws versor::Error unless f0's channels and roughness are finite
    /// and in [0, 1].
    static void checkParameters(const Rgb& f0, float roughness);

    /// f(wo, wi) |cos theta_i|; zero for a mirror, and unless wo and wi are on the same side.
    Rgb eval(const Vec3f& wo, const Vec3f& wi) const;
    /// Solid-angle density of sample(): G1(wo) D(h) / (4 |cos theta_o|); zero for a mirror.
    /// Reflected directions that fall below the horizon are discarded by sample(), so this
    /// density integrates to slightly less than 1 (to 1 / (1 + alpha^2) at normal incidence).
    float pdf(const Vec3f& wo, const Vec3f& wi) const;
    /// A visible normal h from u2 (u1 unused) and wi = wo mirrored about it; weight =
    /// F(wo.h) G2 / G1(wo). Nothing when wi would fall below the horizon or wo.z == 0.
    std::optional<BsdfSample> sample(const Vec3f& wo, float u1, const Vec2f& u2) const;

    /// Delta only for a mirror, non-delta only otherwise.
    BsdfFlags flags() const { return isMirror() ? BsdfFlags{true, false} : BsdfFlags{false, true}; }
    /// F0, for the albedo AOV.
    Rgb albedo() const { return m_f0; }
    /// True when roughness == 0: a perfect mirror (delta).
    bool isMirror() const { return m_ggx.alpha() == 0.0f; }
    /// The GGX alpha in use (0 for a mirror).
    float alpha() const { return m_ggx.alpha(); }

private:
    Rgb m_f0;
    GgxDistribution m_ggx;
};

}  // namespace versor
