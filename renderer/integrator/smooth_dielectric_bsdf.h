// Smooth glass: specular reflection and refraction at an interface between two dielectrics,
// chosen stochastically in proportion to the exact Fresnel reflectance.
#pragma once

#include <optional>

#include "renderer/integrator/bsdf_sample.h"
#include "renderer/math/rgb.h"
#include "renderer/math/vec2.h"
#include "renderer/math/vec3.h"

namespace versor {

/// A smooth dielectric interface with index of refraction `ior` relative to the outside: the
/// side the local normal +z points to is outside, so wo.z > 0 means the path arrives from outside
/// (the refracted ray enters) and wo.z < 0 means it arrives from inside (the ray leaves).
///
/// sample() reflects with probability F (exact unpolarized Fresnel, renderer/integrator/fresnel.h)
/// and refracts with probability 1 - F, so the Fresnel factor cancels from the weight:
///  - reflection: wi = mirror of wo, weight 1, pdf F;
///  - refraction: Snell's law, weight 1 / eta^2, pdf 1 - F, where eta = n_wi / n_wo is the index
///    of the side wi goes to over that of wo's side. The 1 / eta^2 is the radiance scaling of
///    transport: radiance / n^2 is invariant across an interface, so radiance arriving along wi
///    from the medium of index n_wi is worth (n_wo / n_wi)^2 as much on wo's side. (Importance
///    transport, for light tracing, would not scale; Versor traces from the camera only.)
/// Beyond the critical angle F = 1 (total internal reflection). ior == 1 is exactly invisible:
/// wi = -wo, weight 1, bit for bit.
///
/// Both lobes are deltas: eval() and pdf() are zero everywhere.
class SmoothDielectricBsdf {
public:
    /// ior is clamped to [kMinIor, kMaxIor] (NaN becomes 1, invisible), so construction never
    /// fails. Below 1 is allowed: e.g. an air bubble modelled inside water.
    explicit SmoothDielectricBsdf(float ior);

    /// For scene loading: throws versor::Error unless ior is in [kMinIor, kMaxIor].
    static void checkIor(float ior);

    /// The accepted range of ior. Real relative indices lie within [0.25, 4]; the bounds keep the
    /// refraction weight eta^2 or 1 / eta^2 at most 1e4, far from float overflow.
    static constexpr float kMinIor = 0.01f, kMaxIor = 100.0f;

    /// Zero: a delta BSDF has no finite value in any direction.
    Rgb eval(const Vec3f&, const Vec3f&) const { return {}; }
    /// Zero: a delta BSDF has no density.
    float pdf(const Vec3f&, const Vec3f&) const { return 0.0f; }
    /// Chooses reflection when u1 < F, else refraction (u2 unused). Nothing when wo lies in the
    /// tangent plane (wo.z == 0), where there is no side to refract to.
    std::optional<BsdfSample> sample(const Vec3f& wo, float u1, const Vec2f& u2) const;

    /// Delta lobes only.
    BsdfFlags flags() const { return {true, false, true}; }
    /// White: glass transmits or reflects everything, the convention denoisers expect.
    Rgb albedo() const { return {1.0f, 1.0f, 1.0f}; }
    /// The index of refraction inside relative to outside.
    float ior() const { return m_ior; }

private:
    float m_ior;
};

}  // namespace versor
