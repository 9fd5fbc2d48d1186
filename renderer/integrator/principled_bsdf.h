// The principled BSDF: glTF 2.0's metallic-roughness material (with KHR_materials_ior and
// KHR_materials_specular) as one energy-conserving, reciprocal BSDF.
//
// glTF defines the material as mix(dielectric, metal, metallic), where the metal is a GGX lobe
// with Schlick's Fresnel from the base colour and the dielectric is the same GGX lobe with
// Schlick's Fresnel from the ior (f0 = ((ior - 1) / (ior + 1))^2 times specular_color, times
// specular; f90 = specular) layered over a Lambertian base of the base colour. Both lobes share
// the microfacet distribution, and Schlick's form is linear in f0 and f90, so the specular part is
// one GGX lobe with f0 = mix(f0_dielectric, base colour, metallic) and f90 = mix(specular, 1,
// metallic).
//
// Where glTF's reference weights the base by 1 - F(v.h), which is neither energy-conserving nor
// reciprocal for rough lobes, Versor follows Kulla and Conty (2017), as OpenPBR and Blender 4's
// Principled BSDF do:
//  - the energy single scattering loses, 1 - E1(mu) at F = 1, comes back in a diffuse-shaped,
//    reciprocal lobe (1 - E1(mu_o)) (1 - E1(mu_i)) / (pi (1 - E1_avg)), tinted by the Fresnel
//    average as their paper derives, so a white metal reflects everything at every roughness;
//  - the Lambertian base under the dielectric's specular is scaled by
//    (1 - Es(mu_o)) (1 - Es(mu_i)) / (1 - Es_avg), Es the dielectric specular's albedo, which is
//    reciprocal and lets through exactly the energy the specular does not reflect (Kelemen and
//    Szirmay-Kalos 2001): a white dielectric reflects everything too.
// The albedos come from tables (ggx_albedo.h). Sampling picks the specular lobe (visible
// normals) or the cosine-shaped lobes (the base and the multiple-scattering term) in proportion
// to their albedos at wo, and every sample's pdf is pdf(wo, wi) of the same direction, computed
// by the same function, so MIS sees one density.
//
// Transmission (KHR_materials_transmission) replaces the share `transmission` of the dielectric
// (the specular and the base under it) by a real rough interface of the material's ior, not
// glTF's thin-walled default: RoughDielectricLobe, reflection and refraction by the exact Fresnel
// with GGX alpha = roughness^2, the refraction tinted by the base colour, as glTF tints its
// specular BTDF. Its reflection has no specular / specular_color (those shape glTF's Schlick
// term, which an exact Fresnel replaces). Roughness 0 (or ior 1) makes it a delta lobe sampled
// as SmoothDielectricBsdf is: with transmission 1, metallic 0 and a white base the two agree to
// the bit. A transmissive material keeps its geometric-normal orientation (SurfaceShading treats
// it as glass), so wo.z < 0 means wo is inside, where eta is 1 / ior. The refraction is in
// radiance mode (see rough_dielectric_lobe.h). The rough interface is compensated for the energy
// single scattering loses, dividing by its albedo at wo (dielectric_albedo.h): clear glass returns
// everything at every roughness, at the price of reciprocity, f(wo, wi) E(mu_o) / n_o^2 =
// f(wi, wo) E(mu_i) / n_i^2.
// The reflecting lobes stay two-sided: they reflect into wo's hemisphere.
//
// The clear coat (KHR_materials_clearcoat) is a GGX lobe over all of the above, of weight
// `clearcoat`, perceptual roughness `clearcoat_roughness` and Schlick's Fresnel with f0 = 0.04,
// f90 = 1 (glTF's, ior 1.5); its albedo is Ec(mu) = clearcoat (0.04 A(mu) + B(mu)) from the {A, B}
// table. glTF's reference weights what lies under it by 1 - clearcoat F(v.h), which is neither
// reciprocal nor energy-conserving for a rough coat. Versor scales every lobe under the coat by
// (1 - Ec(mu_o)) (1 - Ec(mu_i)), symmetric in o and i, normalised so that it passes on what the
// coat lets through and no more:
//  - the cosine-shaped lobes (the Lambert base and the multiple-scattering lobe, each
//    g(mu_o) g(mu_i) with g = 1 - Es or 1 - E1) by the exact integral of g (1 - Ec) 2 mu, so that
//    from wo they return exactly 1 - Ec(mu_o) times what they return without the coat;
//  - the directional lobes (the specular and the interface) by 1 - Ec_min, the least of
//    1 - Ec over mu, since their energy goes where no integral can know in advance: that never
//    adds energy ((1 - Ec(mu_i)) / (1 - Ec_min) <= 1), where Kelemen's 1 - Ec_avg (as the base's
//    under the specular) would gain up to 5% over a mirror-like layer.
// So a coated material returns at most Ec(mu_o) + (1 - Ec(mu_o)) times what the layer under it
// returns, and a white material under a coat all but what its directional lobes lose. That loss
// is small for a rough layer and grows at grazing angles over a mirror-like one, where the factor
// takes the coat's transmittance twice in one direction whose internal reflections a real layer
// would give back: a white smooth metal under a smooth coat returns 0.77 at 80 degrees (measured
// in principled_clearcoat_test.cpp); a tabulated albedo of the layered whole would be the exact
// fix. pbrt-v4's CoatedDiffuse instead simulates the layers by a stochastic random walk (exact
// but noisy and costly per evaluation); Mitsuba 3's principled adds
// its clearcoat lobe without taking its energy from the base. The coat is two-sided like the
// reflecting lobes, and a transmitting material's refraction passes it on both sides.
#pragma once

#include <optional>

#include "renderer/integrator/bsdf_sample.h"
#include "renderer/integrator/ggx_albedo.h"
#include "renderer/integrator/ggx_distribution.h"
#include "renderer/math/rgb.h"
#include "renderer/math/vec2.h"
#include "renderer/math/vec3.h"

namespace versor {

/// The parameters, as glTF names them.
struct PrincipledParameters {
    Rgb baseColor{0.8f, 0.8f, 0.8f};
    float metallic = 0.0f;
    /// Perceptual roughness; GGX alpha = roughness^2 (0: a mirror-smooth coat, a delta lobe).
    float roughness = 0.5f;
    /// The dielectric's index of refraction (KHR_materials_ior), >= 1.
    float ior = 1.5f;
    /// KHR_materials_specular: the strength of the dielectric's specular and its f0 tint.
    float specular = 1.0f;
    Rgb specularColor{1.0f, 1.0f, 1.0f};
    /// KHR_materials_transmission: the share of the dielectric that is a refracting interface.
    float transmission = 0.0f;
    /// KHR_materials_clearcoat: the coat's weight and perceptual roughness (0: a delta lobe).
    float clearcoat = 0.0f;
    float clearcoatRoughness = 0.0f;
};

class PrincipledBsdf {
public:
    /// Parameters out of range are clamped (NaN colour channels to 0, a NaN roughness to 1, a
    /// NaN or sub-1 ior to 1), so construction never fails and can run per shading point.
    explicit PrincipledBsdf(const PrincipledParameters& parameters);

    /// What eval, pdf and sample need of wo alone (its albedos, the lobe choice, the coat's
    /// share): a shading point's calls share one wo, so from() computes them once for all.
    struct FromWo;
    FromWo from(const Vec3f& wo) const;

    /// f(wo, wi) |cos theta_i|; zero unless wo and wi are on the same side or the material
    /// transmits through a rough interface.
    Rgb eval(const FromWo& from, const Vec3f& wi) const;
    Rgb eval(const Vec3f& wo, const Vec3f& wi) const;
    /// Solid-angle density of sample() returning wi, the delta lobe (roughness 0) left out.
    float pdf(const FromWo& from, const Vec3f& wi) const;
    float pdf(const Vec3f& wo, const Vec3f& wi) const;
    /// u1 picks the lobe, u2 the direction in it.
    std::optional<BsdfSample> sample(const FromWo& from, float u1, const Vec2f& u2) const;
    std::optional<BsdfSample> sample(const Vec3f& wo, float u1, const Vec2f& u2) const;

    BsdfFlags flags() const {
        return {isSmooth() || (transmits() && m_ior == 1.0f) || (isCoated() && isSmoothCoat()), true, true,
                transmits() && !isDeltaInterface()};
    }
    /// The base colour, for the albedo AOV.
    Rgb albedo() const { return m_baseColor; }

private:
    // All but the coat: eval, pdf and sample as the public ones, of the layer under the coat.
    Rgb evalBelowCoat(const FromWo& from, const Vec3f& wi) const;
    float pdfBelowCoat(const FromWo& from, const Vec3f& wi) const;
    std::optional<BsdfSample> sampleBelowCoat(const FromWo& from, float u1, const Vec2f& u2) const;
    // The coat's albedo Ec(mu) and the factor (1 - Ec(mu_o)) (1 - Ec(mu_i)) / (1 - Ec_min) of what
    // lies under it (the cosine-shaped lobes' own normalisations make up the rest, see above).
    float coatAlbedo(float mu) const;
    float belowCoatScale(const FromWo& from, const Vec3f& wi) const;
    bool isCoated() const { return m_clearcoat > 0.0f; }
    bool isSmoothCoat() const { return m_coatGgx.alpha() == 0.0f; }
    // What the lobes need of one direction's cosine mu (see principled_bsdf.cpp).
    struct AtCosine {
        Rgb specularAlbedo;    // single scattering: f0 A(mu) + f90 B(mu)
        float lostToMultiple;  // 1 - E1(mu), E1 = A + B
        Rgb passedToBase;      // 1 - Es(mu), Es the dielectric specular's whole albedo
        float cosine;          // mu
    };
    AtCosine atCosine(float mu) const;
    // The probabilities of sampling the specular lobe and the dielectric interface from wo; the
    // cosine-shaped lobes have the rest.
    struct LobeChoice {
        float specular;
        float interface = 0.0f;
    };

public:
    // Defined here, after the private types it holds; from() fills it.
    struct FromWo {
        Vec3f wo;
        Vec3f o;  // wo mirrored into the upper hemisphere
        AtCosine atO;
        // n beyond the interface / n on o's side: etaFrom(wo) when transmitting, else 1.
        float eta;
        LobeChoice choice;
        float coatChoice = 0.0f;  // the coat's albedo at wo, the probability of sampling it
        // Smith's Lambda(o) and G1(o) of the specular lobe and of the coat (0 where smooth).
        float lambdaO = 0.0f, maskingO = 0.0f;
        float coatLambdaO = 0.0f, coatMaskingO = 0.0f;
    };

private:
    // eval and pdf for i mirrored into the upper hemisphere, from from.o, h their half vector
    // (unused when smooth): sample() reaches the bits eval and pdf do.
    Rgb evalUpper(const FromWo& from, const Vec3f& i, const Vec3f& h) const;
    float pdfUpper(const FromWo& from, const Vec3f& i, const Vec3f& h) const;
    // The refraction through the rough interface (i.z < 0), f |cos_i| and density.
    Rgb evalRefraction(const Vec3f& o, const Vec3f& i, float eta) const;
    float pdfRefraction(const Vec3f& o, const Vec3f& i, const LobeChoice& choice, float eta) const;
    // The half vector the specular lobe needs; none for the smooth (delta) coat.
    Vec3f halfVectorOf(const Vec3f& o, const Vec3f& i) const;
    LobeChoice lobeChoice(const AtCosine& o, float eta) const;
    // The sample of the delta interface: reflection or refraction of wo by the exact Fresnel.
    BsdfSample sampleDeltaInterface(const Vec3f& wo, float u, float choice, float eta) const;
    float etaFrom(const Vec3f& wo) const { return wo.z > 0.0f ? m_ior : 1.0f / m_ior; }
    bool isSmooth() const { return m_ggx.alpha() == 0.0f; }
    bool transmits() const { return m_interfaceWeight > 0.0f; }
    bool isDeltaInterface() const { return isSmooth() || m_ior == 1.0f; }

    Rgb m_baseColor;
    float m_roughness;
    GgxDistribution m_ggx;
    // The specular lobe's Schlick Fresnel, metal and dielectric mixed.
    Rgb m_f0, m_f90;
    // The dielectric's own, for the base's share.
    Rgb m_dielectricF0;
    float m_dielectricF90;
    // Kulla and Conty's Fresnel factors of the multiple-scattering lobe: the dielectric's, and
    // the metal and dielectric mixed.
    Rgb m_dielectricMultipleFresnel, m_multipleFresnel;
    // 1 - E1_avg, the base's normalisation (1 - m) baseColor / (pi (1 - Es_avg)), and its weight
    // (1 - m) baseColor (0 where it has no energy to pass).
    float m_lostToMultipleAverage;
    Rgb m_baseScale, m_baseAlbedoWeight;
    // The interface's index of refraction, its weight (1 - metallic) transmission, and the
    // refraction's tint, that weight times the base colour.
    float m_ior;
    float m_interfaceWeight;
    Rgb m_refractionTint;
    // The coat: its weight, roughness, distribution and 1 / (1 - Ec_min).
    float m_clearcoat;
    float m_coatRoughness;
    GgxDistribution m_coatGgx;
    float m_belowCoatNormalisation = 1.0f;
};

}  // namespace versor
