// The Lambertian BSDF's three operations, written once for one lane (F = float: DiffuseBsdf) and
// eight (the wide shading): f = albedo / pi, two-sided (it reflects into whichever hemisphere wo
// is in), sampled with the cosine-weighted density so that every sample's weight is the albedo.
// Directions are local (normal +z) and point away from the surface.
#pragma once

#include "renderer/integrator/bsdf_sample.h"
#include "renderer/math/lanes.h"
#include "renderer/math/vec2.h"
#include "renderer/math/vec3.h"
#include "renderer/sampling/warp.h"

namespace versor {

/// f(wo, wi) |cos theta_i|; zero unless wo and wi are strictly on the same side.
template <typename F>
VERSOR_LANE_INLINE Vector3<F> lambertEval(const Vector3<F>& albedo, const Vector3<F>& wo, const Vector3<F>& wi) {
    return select(wo.z * wi.z > 0.0f, albedo * (absolute(wi.z) * kInvPi), Vector3<F>{});
}

/// |cos theta_i| / pi on wo's side, zero elsewhere.
template <typename F>
VERSOR_LANE_INLINE F lambertPdf(const Vector3<F>& wo, const Vector3<F>& wi) {
    return select(wo.z * wi.z > 0.0f, cosineHemispherePdf(absolute(wi.z)), F{});
}

/// A cosine-distributed direction on wo's side and its density; the weight is the albedo.
template <typename F>
struct LambertSample {
    /// False where there is no usable sample: wo in the tangent plane (wo.z == 0), or the
    /// disk's rim, which maps to the horizon where the density is zero.
    MaskOf<F> valid;
    Vector3<F> wi;
    F pdf;
};

template <typename F>
VERSOR_LANE_INLINE LambertSample<F> lambertSample(const Vector3<F>& wo, const Vector2<F>& u) {
    Vector3<F> wi = sampleCosineHemisphere(u);
    const MaskOf<F> valid = (wo.z != 0.0f) & (wi.z > 0.0f);
    wi.z = select(wo.z < 0.0f, -wi.z, wi.z);
    // f |cos| / pdf = (albedo / pi) |cos| / (|cos| / pi) = albedo.
    return {valid, wi, cosineHemispherePdf(absolute(wi.z))};
}

/// The Lambertian BSDF of `albedo` as shadeSurface (shading_step.h) takes a BSDF: one lane or
/// eight, every lane diffuse.
template <typename F>
struct LambertLanes {
    Vector3<F> albedo;

    static BsdfFlags flags() { return {false, true, false}; }

    /// The BSDF from one wo, as the shading step calls it.
    struct FromWo {
        const Vector3<F>& albedo;
        const Vector3<F>& wo;

        static BsdfFlags flags() { return LambertLanes::flags(); }
        Vector3<F> eval(const Vector3<F>& wi) const { return lambertEval(albedo, wo, wi); }
        F pdf(const Vector3<F>& wi) const { return lambertPdf(wo, wi); }
        BsdfSampleLanes<F> sample(F /*uLobe*/, const Vector2<F>& u) const {
            const LambertSample<F> s = lambertSample(wo, u);
            return {s.valid, s.wi, albedo, s.pdf, maskOf<F>(false), maskOf<F>(false)};
        }
    };
    /// `wo` must outlive the result, which refers to it.
    FromWo from(const Vector3<F>& wo) const { return {albedo, wo}; }
};

}  // namespace versor
