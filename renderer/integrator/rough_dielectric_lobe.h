// A rough dielectric interface, reflection and refraction through GGX microfacets with the exact
// Fresnel reflectance (Walter, Marschner, Li and Torrance 2007, "Microfacet Models for Refraction
// through Rough Surfaces"; written as pbrt-v4's DielectricBxDF writes it): the principled BSDF's
// transmission lobe.
//
// Directions are given with wo mirrored into the upper hemisphere (o.z > 0): i.z > 0 is a
// reflection, i.z < 0 a refraction, and eta = n(i's side) / n(o's side) of the refraction (the
// ior when o is outside, 1 / ior when inside). Refraction uses the generalized half vector
// h = normalize(o + eta i), turned to +z, and the Jacobian |dh / dwi| = |i.h| / (i.h + o.h / eta)^2.
//
// Transport mode: radiance (Versor traces from the camera). The refraction carries 1 / eta^2,
// as SmoothDielectricBsdf's does, so with n_o and n_i the indices of wo's and wi's sides the
// single-scattering BSDF obeys f(wo, wi) / n_o^2 = f(wi, wo) / n_i^2 (Veach's generalized
// reciprocity), and a furnace conserves L / n^2: the mean of weight * eta^2 over refractions
// (plus the weight of reflections) is its albedo E(mu_o) (dielectric_albedo.h), at most 1.
//
// Energy compensation: eval divides by E(mu_o), reflection and refraction together, so the lobe
// returns all it receives at every incidence (the white furnace returns 1, entering and leaving;
// principled_transmission_test.cpp, FurnaceOfClearGlassReturnsEverything), standing for the
// light that single scattering loses between the microfacets and would leave after more bounces
// (the 1 / E scale of Cycles' glass and of Turquin 2019). It keeps the single-scattering lobe's
// shape and the Fresnel split of reflection and refraction, and sample() and pdf() stay those of
// single scattering. The price: a 1 / E(mu_o) scale is not reciprocal, f(wo, wi) E(mu_o) / n_o^2
// = f(wi, wo) E(mu_i) / n_i^2 instead; Versor only traces from the camera, so the energy matters
// and the symmetry does not. A smooth interface is not this lobe (its E is 1).
#pragma once

#include <optional>

#include "renderer/integrator/ggx_distribution.h"
#include "renderer/math/vec2.h"
#include "renderer/math/vec3.h"

namespace versor {

class RoughDielectricLobe {
public:
    /// ggx with alpha > 0; eta > 0 and != 1 (an index-matched interface is a delta, the caller's).
    RoughDielectricLobe(const GgxDistribution& ggx, float eta) : m_ggx(ggx), m_eta(eta) {}

    /// f(o, i) |cos theta_i| of the reflection (i.z > 0) or the refraction (i.z < 0), compensated.
    float eval(const Vec3f& o, const Vec3f& i) const;
    /// The solid-angle density with which sample() returns i.
    float pdf(const Vec3f& o, const Vec3f& i) const;
    /// A micronormal from o's visible normals (u2), then reflection with the probability of the
    /// Fresnel reflectance at it (uLobe in [0, 1)), else refraction; nothing when the direction
    /// leaves the side it belongs to.
    std::optional<Vec3f> sample(const Vec3f& o, float uLobe, const Vec2f& u2) const;

private:
    // The refraction's half vector, turned to +z; zero when o and i cannot be joined by one
    // (i on o's side of it, or o behind it).
    Vec3f refractionHalfVector(const Vec3f& o, const Vec3f& i) const;
    // What eval and pdf share of a refraction: its half vector, o.h and i.h, the Fresnel
    // transmittance 1 - F(o.h) and the Jacobian's denominator i.h + o.h / eta; none when o and
    // i cannot be joined by one.
    struct Refraction {
        Vec3f h;
        float oDotH, iDotH, transmitted, denominator;
    };
    std::optional<Refraction> refraction(const Vec3f& o, const Vec3f& i) const;

    // f(o, i) |cos theta_i| of single scattering, which eval compensates.
    float singleScattering(const Vec3f& o, const Vec3f& i) const;

    GgxDistribution m_ggx;
    float m_eta;
};

}  // namespace versor
