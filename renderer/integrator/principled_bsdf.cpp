#include "renderer/integrator/principled_bsdf.h"

#include <algorithm>
#include <cmath>

#include "renderer/integrator/bsdf_checks.h"
#include "renderer/integrator/fresnel.h"
#include "renderer/integrator/rough_conductor_bsdf.h"
#include "renderer/integrator/rough_dielectric_lobe.h"
#include "renderer/integrator/smooth_dielectric_bsdf.h"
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

// glTF's clear coat: ior 1.5, f0 = 0.04, f90 = 1.
constexpr float kCoatF0 = 0.04f;
float schlick(float f0, float cosine) {
    const float m = 1.0f - std::clamp(cosine, 0.0f, 1.0f);
    const float m5 = (m * m) * (m * m) * m;
    return f0 + (1.0f - f0) * m5;
}

}  // namespace

PrincipledBsdf::PrincipledBsdf(const PrincipledParameters& p)
    : m_baseColor(clampUnitColour(p.baseColor)), m_roughness(clampOr(p.roughness, 0.0f, 1.0f, 1.0f)),
      m_ggx(alphaOf(m_roughness)), m_clearcoat(clampOr(p.clearcoat, 0.0f, 1.0f, 0.0f)),
      m_coatRoughness(clampOr(p.clearcoatRoughness, 0.0f, 1.0f, 1.0f)), m_coatGgx(alphaOf(m_coatRoughness)) {
    const float metallic = clampOr(p.metallic, 0.0f, 1.0f, 0.0f);
    const float ior = std::max(1.0f, std::isnan(p.ior) ? 1.0f : p.ior);
    const float specular = clampOr(p.specular, 0.0f, 1.0f, 0.0f);
    const float transmission = clampOr(p.transmission, 0.0f, 1.0f, 0.0f);
    // The share of the opaque dielectric (the Schlick specular over the Lambert base).
    const float opaqueDielectric = (1.0f - metallic) * (1.0f - transmission);
    m_ior = std::min(ior, SmoothDielectricBsdf::kMaxIor);
    m_interfaceWeight = (1.0f - metallic) * transmission;
    m_refractionTint = m_baseColor * m_interfaceWeight;
    // KHR_materials_specular: f0 = min(((ior - 1) / (ior + 1))^2 specular_color, 1) specular.
    const float r = (ior - 1.0f) / (ior + 1.0f);
    m_dielectricF0 = clampUnitColour(p.specularColor * (r * r)) * specular;
    m_dielectricF90 = specular;
    const Rgb one{1.0f, 1.0f, 1.0f};
    m_f0 = m_dielectricF0 * opaqueDielectric + m_baseColor * metallic;
    m_f90 = Rgb{m_dielectricF90, m_dielectricF90, m_dielectricF90} * opaqueDielectric + one * metallic;

    const GgxAlbedo average = ggxAverageAlbedo(m_roughness);
    const float e1Average = average.total();
    m_lostToMultipleAverage = std::max(0.0f, 1.0f - e1Average);
    m_dielectricMultipleFresnel =
        multipleScatteringFresnel(m_dielectricF0, Rgb{m_dielectricF90, m_dielectricF90, m_dielectricF90}, e1Average);
    m_multipleFresnel = m_dielectricMultipleFresnel * opaqueDielectric +
                        multipleScatteringFresnel(m_baseColor, one, e1Average) * metallic;
    // Es_avg of the dielectric, single and multiple scattering, for the base's normalisation.
    const Rgb dielectricAverage = m_dielectricF0 * average.a + Rgb{1, 1, 1} * (m_dielectricF90 * average.b) +
                                  m_dielectricMultipleFresnel * m_lostToMultipleAverage;
    const auto baseScale = [](float weight, float passedAverage) {
        return passedAverage > 0.0f ? weight * kInvPi / passedAverage : 0.0f;
    };
    const Rgb baseWeight = m_baseColor * opaqueDielectric;
    m_baseScale = {baseScale(baseWeight.x, 1.0f - dielectricAverage.x),
                   baseScale(baseWeight.y, 1.0f - dielectricAverage.y),
                   baseScale(baseWeight.z, 1.0f - dielectricAverage.z)};
    // The base's albedo from wo is its weight times (1 - Es(mu_o)) where it has energy at all.
    m_baseAlbedoWeight = {m_baseScale.x > 0.0f ? baseWeight.x : 0.0f, m_baseScale.y > 0.0f ? baseWeight.y : 0.0f,
                          m_baseScale.z > 0.0f ? baseWeight.z : 0.0f};
    if (!isCoated()) return;
    // Ec, 1 - Es and 1 - E1 are linear in mu between the table's cosine nodes: Ec's least value is
    // at a node, and Simpson's rule on each segment integrates their products times 2 mu (cubics)
    // exactly.
    constexpr int kSegments = kGgxAlbedoCosines - 1;
    float least = 1.0f;
    for (int k = 0; k <= kSegments; ++k) least = std::min(least, coatAlbedo(float(k) / float(kSegments)));
    const float normalisation = 1.0f - least;
    m_belowCoatNormalisation = 1.0f / normalisation;
    double baseIntegral[3] = {0.0, 0.0, 0.0}, multipleIntegral = 0.0;
    for (int k = 0; k < kSegments; ++k) {
        const float m0 = float(k) / float(kSegments), m1 = float(k + 1) / float(kSegments);
        const float mus[3] = {m0, 0.5f * (m0 + m1), m1};
        const double simpson[3] = {1.0, 4.0, 1.0};
        for (int j = 0; j < 3; ++j) {
            const AtCosine at = atCosine(mus[j]);
            const double w = simpson[j] * double(m1 - m0) / 6.0 * 2.0 * double(mus[j]) * (1.0 - coatAlbedo(mus[j]));
            for (int c = 0; c < 3; ++c) baseIntegral[c] += double(at.passedToBase[c]) * w;
            multipleIntegral += double(at.lostToMultiple) * w;
        }
    }
    // The cosine-shaped lobes under the coat, g(mu_o) g(mu_i) with g = 1 - Es or 1 - E1, take the
    // exact normalisation of g (1 - Ec) instead of 1 - Ec_min: they then pass on exactly what the
    // coat lets through (see the header).
    for (int c = 0; c < 3; ++c)
        if (m_baseScale[c] > 0.0f && baseIntegral[c] > 0.0)
            m_baseScale[c] *= float(double(normalisation) * double(1.0f - dielectricAverage[c]) / baseIntegral[c]);
    if (m_lostToMultipleAverage > 0.0f && multipleIntegral > 0.0)
        m_lostToMultipleAverage = float(multipleIntegral / double(normalisation));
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
    return {m_f0 * e.a + m_f90 * e.b, lost, passed, mu};
}

PrincipledBsdf::LobeChoice PrincipledBsdf::lobeChoice(const AtCosine& o, float eta) const {
    const float specular = mean(o.specularAlbedo);
    // The cosine-shaped lobes' albedos from wo: their normalisations make them the Fresnel
    // factor times 1 - E1(mu_o), and the base's weight times 1 - Es(mu_o).
    const float cosineShaped = (m_lostToMultipleAverage > 0.0f ? mean(m_multipleFresnel) * o.lostToMultiple : 0.0f) +
                               mean(hadamard(m_baseAlbedoWeight, o.passedToBase));
    // The interface's, as a smooth one's: reflected F, refracted (1 - F) times the tint.
    float interface = 0.0f;
    if (transmits()) {
        const float f = dielectricFresnel(o.cosine, eta).reflectance;
        interface = m_interfaceWeight * (f + (1.0f - f) * mean(m_baseColor));
    }
    const float sum = specular + cosineShaped + interface;
    if (!(sum > 0.0f)) return {1.0f, 0.0f};
    return {specular / sum, interface / sum};
}

Rgb PrincipledBsdf::evalUpper(const FromWo& from, const Vec3f& i, const Vec3f& h) const {
    const Vec3f& o = from.o;
    const AtCosine& atO = from.atO;
    const float eta = from.eta;
    Rgb f{};
    // f |cos_i| = F D G2 / (4 |cos_o|), as RoughConductorBsdf.
    if (!isSmooth())
        f = schlick(m_f0, m_f90, dot(o, h)) *
            (m_ggx.density(h) * m_ggx.maskingShadowingG2(from.lambdaO, i) / (4.0f * o.z));
    const AtCosine atI = atCosine(i.z);
    if (m_lostToMultipleAverage > 0.0f)
        f += m_multipleFresnel * (atO.lostToMultiple * atI.lostToMultiple * i.z * kInvPi / m_lostToMultipleAverage);
    f += hadamard(m_baseScale, hadamard(atO.passedToBase, atI.passedToBase)) * i.z;
    // The rough interface's reflection, untinted.
    if (transmits() && !isDeltaInterface()) {
        const float reflected = m_interfaceWeight * RoughDielectricLobe(m_ggx, eta).eval(o, i);
        f += Rgb{reflected, reflected, reflected};
    }
    return f;
}

float PrincipledBsdf::pdfUpper(const FromWo& from, const Vec3f& i, const Vec3f& h) const {
    const Vec3f& o = from.o;
    const LobeChoice& choice = from.choice;
    float density = (1.0f - choice.specular - choice.interface) * cosineHemispherePdf(i.z);
    // G1(wo) D(h) / (4 cos_o), as RoughConductorBsdf::pdf.
    if (!isSmooth()) density += choice.specular * (from.maskingO * m_ggx.density(h) / (4.0f * o.z));
    if (choice.interface > 0.0f && !isDeltaInterface())
        density += choice.interface * RoughDielectricLobe(m_ggx, from.eta).pdf(o, i);
    return density;
}

Rgb PrincipledBsdf::evalRefraction(const Vec3f& o, const Vec3f& i, float eta) const {
    return m_refractionTint * RoughDielectricLobe(m_ggx, eta).eval(o, i);
}

float PrincipledBsdf::pdfRefraction(const Vec3f& o, const Vec3f& i, const LobeChoice& choice, float eta) const {
    return choice.interface * RoughDielectricLobe(m_ggx, eta).pdf(o, i);
}

BsdfSample PrincipledBsdf::sampleDeltaInterface(const Vec3f& wo, float u, float choice, float eta) const {
    const DielectricFresnel fresnel = dielectricFresnel(std::abs(wo.z), eta);
    if (u < fresnel.reflectance) {
        const float weight = m_interfaceWeight / choice;
        return BsdfSample{{-wo.x, -wo.y, wo.z}, {weight, weight, weight}, choice * fresnel.reflectance, true, false};
    }
    if (eta == 1.0f) return BsdfSample{-wo, m_refractionTint * (1.0f / choice), choice, true, true};
    // As SmoothDielectricBsdf: Snell's law, and the radiance scaling 1 / eta^2.
    const Vec3f wi{-wo.x / eta, -wo.y / eta, wo.z > 0.0f ? -fresnel.cosThetaT : fresnel.cosThetaT};
    return BsdfSample{wi, m_refractionTint * (1.0f / (eta * eta * choice)), choice * (1.0f - fresnel.reflectance), true,
                      true};
}

float PrincipledBsdf::coatAlbedo(float mu) const {
    const GgxAlbedo e = ggxAlbedo(mu, m_coatRoughness);
    return m_clearcoat * (kCoatF0 * e.a + e.b);
}

float PrincipledBsdf::belowCoatScale(const FromWo& from, const Vec3f& wi) const {
    return (1.0f - from.coatChoice) * (1.0f - coatAlbedo(std::abs(wi.z))) * m_belowCoatNormalisation;
}

PrincipledBsdf::FromWo PrincipledBsdf::from(const Vec3f& wo) const {
    const Vec3f o = mirroredToUpperHemisphere(wo);
    const AtCosine atO = atCosine(o.z);
    const float eta = transmits() ? etaFrom(wo) : 1.0f;
    FromWo from{wo, o, atO, eta, lobeChoice(atO, eta)};
    if (!isSmooth()) {
        from.lambdaO = m_ggx.lambda(o);
        from.maskingO = GgxDistribution::maskingG1OfLambda(from.lambdaO);
    }
    if (isCoated()) {
        from.coatChoice = coatAlbedo(o.z);
        if (!isSmoothCoat()) {
            from.coatLambdaO = m_coatGgx.lambda(o);
            from.coatMaskingO = GgxDistribution::maskingG1OfLambda(from.coatLambdaO);
        }
    }
    return from;
}

Rgb PrincipledBsdf::eval(const Vec3f& wo, const Vec3f& wi) const { return eval(from(wo), wi); }
float PrincipledBsdf::pdf(const Vec3f& wo, const Vec3f& wi) const { return pdf(from(wo), wi); }
std::optional<BsdfSample> PrincipledBsdf::sample(const Vec3f& wo, float u1, const Vec2f& u2) const {
    return sample(from(wo), u1, u2);
}

Rgb PrincipledBsdf::eval(const FromWo& from, const Vec3f& wi) const {
    if (!isCoated()) return evalBelowCoat(from, wi);
    const Vec3f& wo = from.wo;
    Rgb f = evalBelowCoat(from, wi) * belowCoatScale(from, wi);
    if (wo.z * wi.z > 0.0f && !isSmoothCoat()) {
        const Vec3f& o = from.o;
        const Vec3f i = mirroredToUpperHemisphere(wi);
        const Vec3f h = reflectionHalfVector(o, i);
        const float coat = m_clearcoat * schlick(kCoatF0, dot(o, h)) * m_coatGgx.density(h) *
                           m_coatGgx.maskingShadowingG2(from.coatLambdaO, i) / (4.0f * o.z);
        f += Rgb{coat, coat, coat};
    }
    return f;
}

float PrincipledBsdf::pdf(const FromWo& from, const Vec3f& wi) const {
    if (!isCoated()) return pdfBelowCoat(from, wi);
    const Vec3f& wo = from.wo;
    const float choice = from.coatChoice;
    float density = (1.0f - choice) * pdfBelowCoat(from, wi);
    if (wo.z * wi.z > 0.0f && !isSmoothCoat()) {
        const Vec3f& o = from.o;
        const Vec3f i = mirroredToUpperHemisphere(wi);
        density += choice * (from.coatMaskingO * m_coatGgx.density(reflectionHalfVector(o, i)) / (4.0f * o.z));
    }
    return density;
}

// The coat is chosen with the probability of its albedo at wo; every non-delta sample then takes
// pdf() and eval() of its direction, so that its pdf is pdf()'s to the bit.
std::optional<BsdfSample> PrincipledBsdf::sample(const FromWo& from, float u1, const Vec2f& u2) const {
    if (!isCoated()) return sampleBelowCoat(from, u1, u2);
    const Vec3f& wo = from.wo;
    if (wo.z == 0.0f) return std::nullopt;
    const float choice = from.coatChoice;
    Vec3f wi;
    if (u1 < choice) {
        const Vec3f& o = from.o;
        if (isSmoothCoat()) {
            const float weight = m_clearcoat * schlick(kCoatF0, o.z) / choice;
            return BsdfSample{{-wo.x, -wo.y, wo.z}, {weight, weight, weight}, choice, true, false};
        }
        const Vec3f m = m_coatGgx.sampleVisibleNormal(o, u2);
        const float oDotM = dot(o, m);
        if (!(oDotM > 0.0f)) return std::nullopt;
        const Vec3f i = m * (2.0f * oDotM) - o;
        if (!(i.z > 0.0f)) return std::nullopt;
        wi = {i.x, i.y, wo.z > 0.0f ? i.z : -i.z};
    } else {
        std::optional<BsdfSample> below = sampleBelowCoat(from, (u1 - choice) / (1.0f - choice), u2);
        if (!below) return std::nullopt;
        if (below->isDelta) {
            below->weight *= belowCoatScale(from, below->wi) / (1.0f - choice);
            below->pdf *= 1.0f - choice;
            return below;
        }
        wi = below->wi;
    }
    const float density = pdf(from, wi);
    if (!(density > 0.0f)) return std::nullopt;
    return BsdfSample{wi, eval(from, wi) * (1.0f / density), density, false, wo.z * wi.z < 0.0f};
}

// A refraction's o, wo with z made positive, is from.o: wo.z * wi.z < 0 rules out wo.z = 0.
Rgb PrincipledBsdf::evalBelowCoat(const FromWo& from, const Vec3f& wi) const {
    const Vec3f& wo = from.wo;
    if (!(wo.z * wi.z > 0.0f)) {
        if (!(wo.z * wi.z < 0.0f) || !transmits() || isDeltaInterface()) return {};
        const float side = wo.z > 0.0f ? 1.0f : -1.0f;
        return evalRefraction(from.o, {wi.x, wi.y, side * wi.z}, from.eta);
    }
    const Vec3f i = mirroredToUpperHemisphere(wi);
    return evalUpper(from, i, halfVectorOf(from.o, i));
}

float PrincipledBsdf::pdfBelowCoat(const FromWo& from, const Vec3f& wi) const {
    const Vec3f& wo = from.wo;
    if (!(wo.z * wi.z > 0.0f)) {
        if (!(wo.z * wi.z < 0.0f) || !transmits() || isDeltaInterface()) return 0.0f;
        const float side = wo.z > 0.0f ? 1.0f : -1.0f;
        return pdfRefraction(from.o, {wi.x, wi.y, side * wi.z}, from.choice, from.eta);
    }
    const Vec3f i = mirroredToUpperHemisphere(wi);
    return pdfUpper(from, i, halfVectorOf(from.o, i));
}

std::optional<BsdfSample> PrincipledBsdf::sampleBelowCoat(const FromWo& from, float u1, const Vec2f& u2) const {
    const Vec3f& wo = from.wo;
    if (wo.z == 0.0f) return std::nullopt;
    const float side = wo.z > 0.0f ? 1.0f : -1.0f;
    const Vec3f& o = from.o;
    const float eta = from.eta;
    const LobeChoice& choice = from.choice;
    Vec3f i;
    if (u1 < choice.specular) {
        if (isSmooth()) {
            // The mirror lobe: h is the normal.
            return BsdfSample{{-wo.x, -wo.y, wo.z},
                              schlick(m_f0, m_f90, o.z) * (1.0f / choice.specular),
                              choice.specular,
                              true,
                              false};
        }
        const Vec3f m = m_ggx.sampleVisibleNormal(o, u2);
        const float oDotM = dot(o, m);
        if (!(oDotM > 0.0f)) return std::nullopt;
        i = m * (2.0f * oDotM) - o;
    } else if (u1 < choice.specular + choice.interface) {
        // The interface, with u1's place in its share choosing reflection or refraction.
        const float u = (u1 - choice.specular) / choice.interface;
        if (isDeltaInterface()) return sampleDeltaInterface(wo, u, choice.interface, eta);
        const std::optional<Vec3f> sampled = RoughDielectricLobe(m_ggx, eta).sample(o, u, u2);
        if (!sampled) return std::nullopt;
        i = *sampled;
        if (i.z < 0.0f) {
            const float density = pdfRefraction(o, i, choice, eta);
            if (!(density > 0.0f)) return std::nullopt;
            return BsdfSample{
                {i.x, i.y, side * i.z}, evalRefraction(o, i, eta) * (1.0f / density), density, false, true};
        }
    } else {
        i = sampleCosineHemisphere(u2);
    }
    if (!(i.z > 0.0f)) return std::nullopt;
    // The density of the mixture (every non-delta lobe could have produced wi), computed as
    // pdf() computes it, from the same o, i, h and choice: the same bits.
    const Vec3f h = halfVectorOf(o, i);
    const float density = pdfUpper(from, i, h);
    if (!(density > 0.0f)) return std::nullopt;
    return BsdfSample{{i.x, i.y, side * i.z}, evalUpper(from, i, h) * (1.0f / density), density, false, false};
}

}  // namespace versor
