#include "renderer/integrator/principled_bsdf.h"

#include <algorithm>
#include <cmath>

#include "renderer/integrator/bsdf_checks.h"
#include "renderer/integrator/rough_conductor_bsdf.h"
#include "renderer/sampling/warp.h"

namespace versor {
namespace {

float alphaOf(float roughness) {
    return roughness == 0.0f ? 0.0f : std::max(roughness * roughness, RoughConductorBsdf::kMinAlpha);
}

Rgb schlick(const Rgb& f0, const Rgb& f90, float cosine) {
    const float m = 1.0f - std::clamp(cosine, 0.0f, 1.0f);
    const float m5 = (m * m) * (m * m) * m;
    return f0 + (f90 - f0) * m5;
}

// Kulla and Conty's tint of the multiple-scattering lobe, Favg^2 E_avg / (1 - Favg (1 - E_avg)),
// with Favg = 2 integral of F(mu) mu dmu = f0 + (f90 - f0) / 21 for Schlick's F. 1 for F = 1.
Rgb multipleScatteringFresnel(const Rgb& f0, const Rgb& f90, float e1Average) {
    const Rgb fAverage = f0 + (f90 - f0) * (1.0f / 21.0f);
    const auto channel = [e1Average](float f) { return f * f * e1Average / (1.0f - f * (1.0f - e1Average)); };
    return {channel(fAverage.x), channel(fAverage.y), channel(fAverage.z)};
}

float mean(const Rgb& c) { return (c.x + c.y + c.z) * (1.0f / 3.0f); }

}  // namespace

PrincipledBsdf::PrincipledBsdf(const PrincipledParameters& p)
    : m_baseColor(clampUnitColour(p.baseColor)), m_roughness(clampOr(p.roughness, 0.0f, 1.0f, 1.0f)),
      m_ggx(alphaOf(m_roughness)) {
    const float metallic = clampOr(p.metallic, 0.0f, 1.0f, 0.0f);
    const float ior = std::max(1.0f, std::isnan(p.ior) ? 1.0f : p.ior);
    const float specular = clampOr(p.specular, 0.0f, 1.0f, 0.0f);
    // KHR_materials_specular: f0 = min(((ior - 1) / (ior + 1))^2 specular_color, 1) specular.
    const float r = (ior - 1.0f) / (ior + 1.0f);
    m_dielectricF0 = clampUnitColour(p.specularColor * (r * r)) * specular;
    m_dielectricF90 = specular;
    const Rgb one{1.0f, 1.0f, 1.0f};
    m_f0 = m_dielectricF0 * (1.0f - metallic) + m_baseColor * metallic;
    m_f90 = Rgb{m_dielectricF90, m_dielectricF90, m_dielectricF90} * (1.0f - metallic) + one * metallic;

    const GgxAlbedo average = ggxAverageAlbedo(m_roughness);
    const float e1Average = average.total();
    m_lostToMultipleAverage = std::max(0.0f, 1.0f - e1Average);
    m_dielectricMultipleFresnel =
        multipleScatteringFresnel(m_dielectricF0, Rgb{m_dielectricF90, m_dielectricF90, m_dielectricF90}, e1Average);
    m_multipleFresnel = m_dielectricMultipleFresnel * (1.0f - metallic) +
                        multipleScatteringFresnel(m_baseColor, one, e1Average) * metallic;
    // Es_avg of the dielectric, single and multiple scattering, for the base's normalisation.
    const Rgb dielectricAverage = m_dielectricF0 * average.a + Rgb{1, 1, 1} * (m_dielectricF90 * average.b) +
                                  m_dielectricMultipleFresnel * m_lostToMultipleAverage;
    const auto baseScale = [](float weight, float passedAverage) {
        return passedAverage > 0.0f ? weight * kInvPi / passedAverage : 0.0f;
    };
    const Rgb baseWeight = m_baseColor * (1.0f - metallic);
    m_baseScale = {baseScale(baseWeight.x, 1.0f - dielectricAverage.x),
                   baseScale(baseWeight.y, 1.0f - dielectricAverage.y),
                   baseScale(baseWeight.z, 1.0f - dielectricAverage.z)};
    // The base's albedo from wo is (1 - m) baseColor (1 - Es(mu_o)) where it has energy at all.
    m_baseAlbedoWeight = {m_baseScale.x > 0.0f ? baseWeight.x : 0.0f, m_baseScale.y > 0.0f ? baseWeight.y : 0.0f,
                          m_baseScale.z > 0.0f ? baseWeight.z : 0.0f};
}

Vec3f PrincipledBsdf::halfVectorOf(const Vec3f& o, const Vec3f& i) const {
    return isSmooth() ? Vec3f{} : reflectionHalfVector(o, i);
}

PrincipledBsdf::AtCosine PrincipledBsdf::atCosine(float mu) const {
    const GgxAlbedo e = ggxAlbedo(mu, m_roughness);
    const float lost = std::max(0.0f, 1.0f - e.total());
    const Rgb dielectric =
        m_dielectricF0 * e.a + Rgb{1, 1, 1} * (m_dielectricF90 * e.b) + m_dielectricMultipleFresnel * lost;
    const Rgb passed{std::max(0.0f, 1.0f - dielectric.x), std::max(0.0f, 1.0f - dielectric.y),
                     std::max(0.0f, 1.0f - dielectric.z)};
    return {m_f0 * e.a + m_f90 * e.b, lost, passed};
}

float PrincipledBsdf::specularChoice(const AtCosine& o) const {
    const float specular = mean(o.specularAlbedo);
    // The cosine-shaped lobes' albedos from wo: their normalisations make them the Fresnel
    // factor times 1 - E1(mu_o), and the base's weight times 1 - Es(mu_o).
    const float cosineShaped = (m_lostToMultipleAverage > 0.0f ? mean(m_multipleFresnel) * o.lostToMultiple : 0.0f) +
                               mean(hadamard(m_baseAlbedoWeight, o.passedToBase));
    const float sum = specular + cosineShaped;
    return sum > 0.0f ? specular / sum : 1.0f;
}

Rgb PrincipledBsdf::evalUpper(const Vec3f& o, const Vec3f& i, const Vec3f& h, const AtCosine& atO) const {
    Rgb f{};
    // f |cos_i| = F D G2 / (4 |cos_o|), as RoughConductorBsdf.
    if (!isSmooth())
        f = schlick(m_f0, m_f90, dot(o, h)) * (m_ggx.density(h) * m_ggx.maskingShadowingG2(o, i) / (4.0f * o.z));
    const AtCosine atI = atCosine(i.z);
    if (m_lostToMultipleAverage > 0.0f)
        f += m_multipleFresnel * (atO.lostToMultiple * atI.lostToMultiple * i.z * kInvPi / m_lostToMultipleAverage);
    f += hadamard(m_baseScale, hadamard(atO.passedToBase, atI.passedToBase)) * i.z;
    return f;
}

float PrincipledBsdf::pdfUpper(const Vec3f& o, const Vec3f& i, const Vec3f& h, float specularChoice) const {
    float density = (1.0f - specularChoice) * cosineHemispherePdf(i.z);
    // G1(wo) D(h) / (4 cos_o), as RoughConductorBsdf::pdf.
    if (!isSmooth()) density += specularChoice * (m_ggx.maskingG1(o) * m_ggx.density(h) / (4.0f * o.z));
    return density;
}

Rgb PrincipledBsdf::eval(const Vec3f& wo, const Vec3f& wi) const {
    if (!(wo.z * wi.z > 0.0f)) return {};
    const Vec3f o = mirroredToUpperHemisphere(wo), i = mirroredToUpperHemisphere(wi);
    return evalUpper(o, i, halfVectorOf(o, i), atCosine(o.z));
}

float PrincipledBsdf::pdf(const Vec3f& wo, const Vec3f& wi) const {
    if (!(wo.z * wi.z > 0.0f)) return 0.0f;
    const Vec3f o = mirroredToUpperHemisphere(wo), i = mirroredToUpperHemisphere(wi);
    return pdfUpper(o, i, halfVectorOf(o, i), specularChoice(atCosine(o.z)));
}

std::optional<BsdfSample> PrincipledBsdf::sample(const Vec3f& wo, float u1, const Vec2f& u2) const {
    if (wo.z == 0.0f) return std::nullopt;
    const float side = wo.z > 0.0f ? 1.0f : -1.0f;
    const Vec3f o = mirroredToUpperHemisphere(wo);
    const AtCosine atO = atCosine(o.z);
    const float choice = specularChoice(atO);
    Vec3f i;
    if (u1 < choice) {
        if (isSmooth()) {
            // The mirror lobe: h is the normal.
            return BsdfSample{{-wo.x, -wo.y, wo.z}, schlick(m_f0, m_f90, o.z) * (1.0f / choice), choice, true, false};
        }
        const Vec3f m = m_ggx.sampleVisibleNormal(o, u2);
        const float oDotM = dot(o, m);
        if (!(oDotM > 0.0f)) return std::nullopt;
        i = m * (2.0f * oDotM) - o;
    } else {
        i = sampleCosineHemisphere(u2);
    }
    if (!(i.z > 0.0f)) return std::nullopt;
    // The density of the mixture (every non-delta lobe could have produced wi), computed as
    // pdf() computes it, from the same o, i, h and choice: the same bits.
    const Vec3f h = halfVectorOf(o, i);
    const float density = pdfUpper(o, i, h, choice);
    if (!(density > 0.0f)) return std::nullopt;
    return BsdfSample{{i.x, i.y, side * i.z}, evalUpper(o, i, h, atO) * (1.0f / density), density, false, false};
}

}  // namespace versor
