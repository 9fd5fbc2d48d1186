// What every BSDF returns from sampling, and the flags that tell the integrator which kinds of
// lobes a BSDF has. All directions are in the local shading frame (normal = +z,
// renderer/math/frame.h) and point AWAY from the surface.
#pragma once

#include "renderer/math/lanes.h"
#include "renderer/math/rgb.h"
#include "renderer/math/vec3.h"

namespace versor {

/// One sampled scattering direction.
struct BsdfSample {
    /// The incident direction (towards the light, away from the surface), unit length.
    Vec3f wi;
    /// f(wo, wi) * |cos theta_i| / pdf: the factor the path throughput is multiplied by.
    Rgb weight;
    /// For a non-delta sample, the solid-angle density of wi, equal to Bsdf::pdf(wo, wi). For a
    /// delta sample, the discrete probability of the lobe chosen (1 for a mirror; F or 1 - F for
    /// glass), as in pbrt-v4: it is not a density and must not enter MIS.
    float pdf = 0.0f;
    /// True for a specular (Dirac delta) lobe: eval() and pdf() are 0 in that direction, so light
    /// sampling cannot reach it and the integrator must not apply MIS to it.
    bool isDelta = false;
    /// True when wi is on the other side of the surface from wo (refraction).
    bool isTransmission = false;
};

/// A BSDF sample (BsdfSample) in lanes.
template <typename F>
struct BsdfSampleLanes {
    MaskOf<F> valid;  // false: no sample (the path ends)
    Vector3<F> wi, weight;
    F pdf;
    MaskOf<F> isDelta, isTransmission;
};

/// Which kinds of lobes a BSDF has, for the integrator to decide whether light sampling is
/// worth doing (a BSDF with no non-delta lobe gains nothing from it) and which random numbers
/// sampling consumes.
struct BsdfFlags {
    bool hasDelta = false;
    bool hasNonDelta = false;
    /// sample() chooses among lobes with its u1 argument; when false it ignores u1, so the
    /// integrator need not draw one.
    bool usesLobeSample = false;
    /// A non-delta lobe refracts: light sampling must gather from both sides of the surface.
    bool hasNonDeltaTransmission = false;
};

}  // namespace versor
