#include "renderer/integrator/diffuse_bsdf.h"

#include <cmath>

#include "renderer/integrator/bsdf_checks.h"
#include "renderer/sampling/warp.h"

namespace versor {

DiffuseBsdf::DiffuseBsdf(const Rgb& albedo) : m_albedo(clampUnitColour(albedo)) {}

void DiffuseBsdf::checkAlbedo(const Rgb& albedo) { requireUnitColour("diffuse", "albedo", albedo); }

Rgb DiffuseBsdf::eval(const Vec3f& wo, const Vec3f& wi) const {
    if (!(wo.z * wi.z > 0.0f)) return {};
    return m_albedo * (std::abs(wi.z) * kInvPi);
}

float DiffuseBsdf::pdf(const Vec3f& wo, const Vec3f& wi) const {
    if (!(wo.z * wi.z > 0.0f)) return 0.0f;
    return cosineHemispherePdf(std::abs(wi.z));
}

std::optional<BsdfSample> DiffuseBsdf::sample(const Vec3f& wo, float, const Vec2f& u2) const {
    if (wo.z == 0.0f) return std::nullopt;
    Vec3f wi = sampleCosineHemisphere(u2);
    // The disk's rim maps to the horizon, where the density is zero: not a usable sample.
    if (wi.z <= 0.0f) return std::nullopt;
    if (wo.z < 0.0f) wi.z = -wi.z;
    // f |cos| / pdf = (albedo / pi) |cos| / (|cos| / pi) = albedo.
    return BsdfSample{wi, m_albedo, cosineHemispherePdf(std::abs(wi.z)), false, false};
}

}  // namespace versor
