#include "renderer/integrator/rough_conductor_bsdf.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "renderer/core/error.h"
#include "renderer/integrator/bsdf_checks.h"
#include "renderer/integrator/fresnel.h"

namespace versor {
namespace {

float alphaOf(float roughness) {
    const float r = clampOr(roughness, 0.0f, 1.0f, 1.0f);
    return r == 0.0f ? 0.0f : std::max(r * r, RoughConductorBsdf::kMinAlpha);
}

}  // namespace

RoughConductorBsdf::RoughConductorBsdf(const Rgb& f0, float roughness)
    : m_f0(clampUnitColour(f0)), m_ggx(alphaOf(roughness)) {}

void RoughConductorBsdf::checkParameters(const Rgb& f0, float roughness) {
    requireUnitColour("rough conductor", "colour (F0)", f0);
    if (!(roughness >= 0.0f && roughness <= 1.0f))
        throw Error(fmt::format("rough conductor BSDF: roughness must be in [0, 1], found {}", roughness));
}

Rgb RoughConductorBsdf::eval(const Vec3f& wo, const Vec3f& wi) const {
    if (isMirror() || !(wo.z * wi.z > 0.0f)) return {};
    const Vec3f o = mirroredToUpperHemisphere(wo), i = mirroredToUpperHemisphere(wi);
    const Vec3f h = reflectionHalfVector(o, i);
    // f |cos_i| = F D G2 / (4 |cos_o|).
    const float scale = m_ggx.density(h) * m_ggx.maskingShadowingG2(o, i) / (4.0f * o.z);
    return fresnelSchlick(m_f0, dot(o, h)) * scale;
}

float RoughConductorBsdf::pdf(const Vec3f& wo, const Vec3f& wi) const {
    if (isMirror() || !(wo.z * wi.z > 0.0f)) return 0.0f;
    const Vec3f o = mirroredToUpperHemisphere(wo), i = mirroredToUpperHemisphere(wi);
    const Vec3f h = reflectionHalfVector(o, i);
    // D_wo(h) / (4 wo.h) with D_wo(h) = G1(wo) (wo.h) D(h) / cos_o: the wo.h factors cancel.
    return m_ggx.maskingG1(o) * m_ggx.density(h) / (4.0f * o.z);
}

std::optional<BsdfSample> RoughConductorBsdf::sample(const Vec3f& wo, float, const Vec2f& u2) const {
    if (wo.z == 0.0f) return std::nullopt;
    const float side = wo.z > 0.0f ? 1.0f : -1.0f;
    const Vec3f o = mirroredToUpperHemisphere(wo);
    if (isMirror()) {
        return BsdfSample{{-wo.x, -wo.y, wo.z}, fresnelSchlick(m_f0, o.z), 1.0f, true, false};
    }
    const Vec3f m = m_ggx.sampleVisibleNormal(o, u2);
    const float oDotM = dot(o, m);
    if (!(oDotM > 0.0f)) return std::nullopt;
    const Vec3f i = m * (2.0f * oDotM) - o;
    if (!(i.z > 0.0f)) return std::nullopt;  // single scattering: the ray would enter the surface
    // pdf and weight use the half vector of the rounded wi, exactly as pdf() and eval() do, so
    // that MIS sees the same density from both strategies.
    const Vec3f h = reflectionHalfVector(o, i);
    const float g1 = m_ggx.maskingG1(o);
    const float pdf = g1 * m_ggx.density(h) / (4.0f * o.z);
    if (!(pdf > 0.0f)) return std::nullopt;
    // (F D G2 / (4 cos_o)) / (G1 D / (4 cos_o)) = F G2 / G1: D cancels, so no large/small ratio.
    const Rgb weight = fresnelSchlick(m_f0, dot(o, h)) * (m_ggx.maskingShadowingG2(o, i) / g1);
    return BsdfSample{{i.x, i.y, side * i.z}, weight, pdf, false, false};
}

}  // namespace versor
