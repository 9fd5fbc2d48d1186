// The Lambertian BSDF: light scattered equally in all directions of the hemisphere it arrived
// from, sampled with the cosine-weighted density so that every sample's weight is the albedo.
// Evaluation and sampling are inline (renderer/integrator/lambert.h, shared with the eight-lane
// shading): they run at nearly every shading point.
#pragma once

#include <optional>

#include "renderer/integrator/bsdf_sample.h"
#include "renderer/integrator/lambert.h"
#include "renderer/math/rgb.h"
#include "renderer/math/vec2.h"
#include "renderer/math/vec3.h"

namespace versor {

/// Lambertian reflection f = albedo / pi. Two-sided: it reflects into whichever hemisphere wo is
/// in, so single-sided meshes shade the same from both faces. Directions are local (normal +z)
/// and point away from the surface.
class DiffuseBsdf {
public:
    /// Each channel of albedo is clamped to [0, 1] (more would create energy; NaN becomes 0), so
    /// construction never fails and is cheap enough to do per shading point from a texture.
    explicit DiffuseBsdf(const Rgb& albedo);

    /// For scene loading: throws versor::Error unless every channel is finite and in [0, 1].
    static void checkAlbedo(const Rgb& albedo);

    /// f(wo, wi) |cos theta_i|; zero unless wo and wi are strictly on the same side.
    Rgb eval(const Vec3f& wo, const Vec3f& wi) const { return lambertEval(m_albedo, wo, wi); }
    /// |cos theta_i| / pi on wo's side, zero elsewhere.
    float pdf(const Vec3f& wo, const Vec3f& wi) const { return lambertPdf(wo, wi); }
    /// A cosine-distributed wi on wo's side from u2 (u1 unused); weight = albedo exactly.
    /// Nothing when wo lies in the tangent plane (wo.z == 0).
    std::optional<BsdfSample> sample(const Vec3f& wo, float /*u1*/, const Vec2f& u2) const {
        const LambertSample<float> s = lambertSample(wo, u2);
        if (!s.valid) return std::nullopt;
        return BsdfSample{s.wi, m_albedo, s.pdf, false, false};
    }

    /// One non-delta lobe.
    BsdfFlags flags() const { return {false, true}; }
    /// The albedo, for the albedo AOV.
    Rgb albedo() const { return m_albedo; }

private:
    Rgb m_albedo;
};

}  // namespace versor
