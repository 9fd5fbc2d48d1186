// The principled BSDF's clear coat (KHR_materials_clearcoat): a GGX lobe of f0 0.04 over the
// rest, which it scales by (1 - Ec(mu_o)) (1 - Ec(mu_i)), normalised per kind of lobe
// (principled_bsdf.h).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "renderer/integrator/ggx_albedo.h"
#include "renderer/integrator/principled_bsdf.h"
#include "tests/unit/integrator/bsdf_test_util.h"

namespace versor {
namespace {

PrincipledParameters coated(float metallic, float roughness, float coatRoughness) {
    PrincipledParameters p;
    p.baseColor = {1.0f, 1.0f, 1.0f};
    p.metallic = metallic;
    p.roughness = roughness;
    p.clearcoat = 1.0f;
    p.clearcoatRoughness = coatRoughness;
    return p;
}

struct Albedo {
    double mean = 0.0, stdError = 0.0;
};

Albedo albedoBySampling(const PrincipledBsdf& bsdf, const Vec3f& wo, int n, unsigned seed) {
    test::RandomDirections random(seed);
    double sum = 0.0, sumSq = 0.0;
    for (int i = 0; i < n; ++i) {
        const auto s = bsdf.sample(wo, random.next1D(), random.next2D());
        if (!s) continue;
        sum += s->weight.x;
        sumSq += double(s->weight.x) * s->weight.x;
    }
    const double mean = sum / n;
    return {mean, std::sqrt(std::max(0.0, sumSq / n - mean * mean) / n)};
}

// A coat over a black layer reflects what the table says a GGX lobe of f0 0.04 does.
TEST(PrincipledClearcoat, CoatAloneReflectsItsTabulatedAlbedo) {
    unsigned seed = 1;
    for (const float coatRoughness : {0.0f, 0.3f, 0.7f})
        for (const double theta : {0.0, 60.0}) {
            SCOPED_TRACE(testing::Message() << "coat roughness " << coatRoughness << ", theta_o " << theta);
            PrincipledParameters p = coated(0.0f, 0.5f, coatRoughness);
            p.baseColor = {0.0f, 0.0f, 0.0f};
            p.specular = 0.0f;
            const Vec3f wo = test::direction(theta, 30);
            const GgxAlbedo e = ggxAlbedo(wo.z, coatRoughness);
            const Albedo a = albedoBySampling(PrincipledBsdf(p), wo, 1 << 16, seed++);
            EXPECT_NEAR(a.mean, 0.04 * e.a + e.b, 0.003 + 4.0 * a.stdError);
        }
}

// Under a coat, a white material returns at most everything. A white dielectric returns all of
// it up to 45 degrees (its base and multiple-scattering lobes are normalised exactly; only its
// specular loses, a little); a mirror-like layer (a smooth metal, or a smooth dielectric's
// specular) loses more at grazing angles, where the factor takes the coat's transmittance
// 1 - Ec(mu) twice in one direction that the layers' internal reflections would give back
// (measured, 2^16 samples: smooth metal under a smooth coat 1.000 / 0.998 / 0.772 at 0 / 45 / 80
// degrees; a smooth dielectric 1.000 / 0.999 / 0.906; a dielectric of roughness 0.5 under a
// smooth coat 0.999 / 0.997 / 0.981; a metal of roughness 0.5 0.986 / 0.969 / 0.943).
TEST(PrincipledClearcoat, WhiteFurnaceUnderACoatIsAtMostOne) {
    const int n = 1 << 16;
    unsigned seed = 10;
    for (const float metallic : {0.0f, 1.0f})
        for (const float roughness : {0.0f, 0.5f})
            for (const float coatRoughness : {0.0f, 0.3f, 1.0f})
                for (const double theta : {0.0, 45.0, 80.0}) {
                    SCOPED_TRACE(testing::Message() << "metallic " << metallic << ", roughness " << roughness
                                                    << ", coat roughness " << coatRoughness << ", theta_o " << theta);
                    const Albedo a = albedoBySampling(PrincipledBsdf(coated(metallic, roughness, coatRoughness)),
                                                      test::direction(theta, 20), n, seed++);
                    std::printf("coated white furnace: metallic %.0f roughness %.1f coat %.1f theta %2.0f: %.4f\n",
                                metallic, roughness, coatRoughness, theta, a.mean);
                    EXPECT_LE(a.mean, 1.0 + 4.0 * a.stdError + 1e-6);
                    EXPECT_GE(a.mean, (theta < 60.0 ? 0.96 : 0.76) - 4.0 * a.stdError);
                    if (metallic == 0.0f && theta < 60.0) {
                        EXPECT_NEAR(a.mean, 1.0, 0.004 + 4.0 * a.stdError);
                    }
                }
}

// With transmission the interface under the coat is smooth: a rough one's energy compensation is
// not reciprocal (rough_dielectric_lobe.h; its own test undoes it, principled_transmission_test).
TEST(PrincipledClearcoat, IsReciprocalWithTransmissionToo) {
    test::RandomDirections random(7);
    for (const float transmission : {0.0f, 0.6f})
        for (const float coatRoughness : {0.1f, 0.6f}) {
            PrincipledParameters p = coated(0.3f, transmission > 0.0f ? 0.0f : 0.4f, coatRoughness);
            p.baseColor = {0.7f, 0.3f, 0.5f};
            p.clearcoat = 0.8f;
            p.transmission = transmission;
            const PrincipledBsdf bsdf(p);
            for (int k = 0; k < 2000; ++k) {
                const Vec3f wo = random.next(), wi = random.next();
                if (std::abs(wo.z) < 1e-2f || std::abs(wi.z) < 1e-2f) continue;
                // Radiance mode: a refraction carries (n_i / n_o)^2 one way (principled_bsdf.h).
                const float nO = wo.z > 0.0f ? 1.0f : 1.5f, nI = wi.z > 0.0f ? 1.0f : 1.5f;
                const float scale = wo.z * wi.z < 0.0f ? (nI * nI) / (nO * nO) : 1.0f;
                const Rgb forward = bsdf.eval(wo, wi) * (scale / std::abs(wi.z));
                const Rgb backward = bsdf.eval(wi, wo) * (1.0f / std::abs(wo.z));
                for (int c = 0; c < 3; ++c)
                    ASSERT_LE(std::abs(forward[c] - backward[c]), 1e-4f * std::max(forward[c], backward[c]) + 1e-5f)
                        << transmission << " " << coatRoughness << " " << k;
            }
        }
}

TEST(PrincipledClearcoat, SamplesCarryTheirOwnPdfToTheBit) {
    test::RandomDirections random(3);
    for (const float coatRoughness : {0.0f, 0.2f, 0.8f})
        for (const float transmission : {0.0f, 0.5f}) {
            PrincipledParameters p = coated(0.3f, 0.5f, coatRoughness);
            p.transmission = transmission;
            const PrincipledBsdf bsdf(p);
            EXPECT_EQ(bsdf.flags().hasDelta, coatRoughness == 0.0f);
            int deltas = 0;
            for (int k = 0; k < 4000; ++k) {
                const Vec3f wo = random.next();
                const auto s = bsdf.sample(wo, random.next1D(), random.next2D());
                if (!s) continue;
                if (s->isDelta) {
                    ++deltas;
                    continue;
                }
                ASSERT_EQ(s->pdf, bsdf.pdf(wo, s->wi));
                ASSERT_EQ(s->weight, bsdf.eval(wo, s->wi) * (1.0f / s->pdf));
            }
            // A smooth coat is a delta lobe, chosen with its albedo's probability (4% or more).
            if (coatRoughness == 0.0f) {
                EXPECT_GT(deltas, 100);
            } else {
                EXPECT_EQ(deltas, 0);
            }
        }
}

}  // namespace
}  // namespace versor
