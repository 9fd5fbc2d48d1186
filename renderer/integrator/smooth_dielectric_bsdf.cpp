#include "renderer/integrator/smooth_dielectric_bsdf.h"

#include <cmath>

#include <fmt/format.h>

#include "renderer/core/error.h"
#include "renderer/integrator/bsdf_checks.h"
#include "renderer/integrator/fresnel.h"

namespace versor {

SmoothDielectricBsdf::SmoothDielectricBsdf(float ior) : m_ior(clampOr(ior, kMinIor, kMaxIor, 1.0f)) {}

void SmoothDielectricBsdf::checkIor(float ior) {
    if (!(ior >= kMinIor && ior <= kMaxIor))
        throw Error(fmt::format("smooth dielectric BSDF: index of refraction must be in [{}, {}], found {}", kMinIor,
                                kMaxIor, ior));
}

std::optional<BsdfSample> SmoothDielectricBsdf::sample(const Vec3f& wo, float u1, const Vec2f&) const {
    if (wo.z == 0.0f) return std::nullopt;
    const bool entering = wo.z > 0.0f;
    const float eta = entering ? m_ior : 1.0f / m_ior;  // n_wi / n_wo for the refracted direction
    const DielectricFresnel fresnel = dielectricFresnel(std::abs(wo.z), eta);
    if (u1 < fresnel.reflectance)
        return BsdfSample{{-wo.x, -wo.y, wo.z}, {1.0f, 1.0f, 1.0f}, fresnel.reflectance, true, false};
    if (eta == 1.0f) return BsdfSample{-wo, {1.0f, 1.0f, 1.0f}, 1.0f, true, true};
    // Snell: the tangential part shrinks by 1/eta and flips (wi points away on the far side);
    // |wi|^2 = sin_t^2 + cos_t^2 = 1.
    const Vec3f wi{-wo.x / eta, -wo.y / eta, entering ? -fresnel.cosThetaT : fresnel.cosThetaT};
    const float scale = 1.0f / (eta * eta);
    return BsdfSample{wi, {scale, scale, scale}, 1.0f - fresnel.reflectance, true, true};
}

}  // namespace versor
