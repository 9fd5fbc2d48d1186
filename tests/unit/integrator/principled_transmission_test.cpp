// The principled BSDF's transmission (KHR_materials_transmission): a rough dielectric interface
// in radiance mode, which reduces to SmoothDielectricBsdf when smooth.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "renderer/integrator/dielectric_albedo.h"
#include "renderer/integrator/material.h"
#include "renderer/integrator/principled_bsdf.h"
#include "renderer/integrator/smooth_dielectric_bsdf.h"
#include "tests/unit/integrator/bsdf_test_util.h"

namespace versor {
namespace {

// Clear glass: all transmission, a white base (the refraction's tint), no metal.
PrincipledParameters glass(float roughness, float transmission = 1.0f) {
    PrincipledParameters p;
    p.baseColor = {1.0f, 1.0f, 1.0f};
    p.metallic = 0.0f;
    p.roughness = roughness;
    p.ior = 1.5f;
    p.transmission = transmission;
    return p;
}

// eta = n(wi's side) / n(wo's side) of a refraction (wo.z > 0 is outside).
float etaOfRefraction(const Vec3f& wo, float ior) { return wo.z > 0.0f ? ior : 1.0f / ior; }

TEST(PrincipledTransmission, SmoothGlassIsSmoothDielectricToTheBit) {
    const PrincipledBsdf principled(glass(0.0f));
    const SmoothDielectricBsdf smooth(1.5f);
    EXPECT_TRUE(principled.flags().hasDelta);
    EXPECT_FALSE(principled.flags().hasNonDeltaTransmission);
    test::RandomDirections random(11);
    int refracted = 0;
    for (int k = 0; k < 4000; ++k) {
        const Vec3f wo = random.next();
        const float u1 = random.next1D();
        const Vec2f u2 = random.next2D();
        const auto a = principled.sample(wo, u1, u2), b = smooth.sample(wo, u1, u2);
        ASSERT_EQ(a.has_value(), b.has_value());
        if (!a) continue;
        ASSERT_TRUE(a->isDelta);
        ASSERT_EQ(a->isTransmission, b->isTransmission);
        ASSERT_EQ(a->wi, b->wi);
        ASSERT_EQ(a->weight, b->weight);
        ASSERT_EQ(a->pdf, b->pdf);
        if (a->isTransmission) ++refracted;
    }
    EXPECT_GT(refracted, 2000);
}

TEST(PrincipledTransmission, RoughSamplesCarryTheirOwnPdfToTheBitOnBothSides) {
    test::RandomDirections random(12);
    for (const float transmission : {1.0f, 0.6f})
        for (const float roughness : {0.3f, 0.7f, 1.0f}) {
            PrincipledParameters p = glass(roughness, transmission);
            p.baseColor = {0.9f, 0.6f, 0.3f};
            p.metallic = 0.2f;
            const PrincipledBsdf bsdf(p);
            EXPECT_TRUE(bsdf.flags().hasNonDeltaTransmission);
            EXPECT_FALSE(bsdf.flags().hasDelta);
            int entering = 0, leaving = 0;
            for (int k = 0; k < 4000; ++k) {
                const Vec3f wo = random.next();
                const auto s = bsdf.sample(wo, random.next1D(), random.next2D());
                if (!s) continue;
                ASSERT_FALSE(s->isDelta);
                ASSERT_EQ(s->isTransmission, s->wi.z * wo.z < 0.0f);
                ASSERT_EQ(s->pdf, bsdf.pdf(wo, s->wi)) << roughness << " " << k;
                ASSERT_EQ(s->weight, bsdf.eval(wo, s->wi) * (1.0f / s->pdf));
                if (s->isTransmission) ++(wo.z > 0.0f ? entering : leaving);
            }
            EXPECT_GT(entering, 200);
            EXPECT_GT(leaving, 100);
        }
}

// Radiance mode: single scattering has f(wo, wi) / n_o^2 = f(wi, wo) / n_i^2 for a refraction,
// f(wo, wi) = f(wi, wo) for a reflection (n_o, n_i the indices of wo's and wi's sides); the
// energy compensation divides by E(mu_o) of wo's side (rough_dielectric_lobe.h), so undoing it
// each way must give that back. Clear, tinted glass: the interface is the only lobe.
TEST(PrincipledTransmission, IsReciprocalWithTheIndicesSquaredOnceUncompensated) {
    test::RandomDirections random(13);
    for (const float roughness : {0.3f, 0.7f, 1.0f}) {
        PrincipledParameters p = glass(roughness);
        p.baseColor = {0.7f, 0.3f, 0.5f};
        const PrincipledBsdf bsdf(p);
        const float alpha = roughness * roughness;
        const auto albedo = [alpha](const Vec3f& w) {
            return roughDielectricAlbedo(std::abs(w.z), alpha, etaOfRefraction(w, 1.5f));
        };
        int refractions = 0, uneven = 0;
        for (int k = 0; k < 4000; ++k) {
            const Vec3f wo = random.next(), wi = random.next();
            if (std::abs(wo.z) < 1e-2f || std::abs(wi.z) < 1e-2f) continue;
            const Rgb forward = bsdf.eval(wo, wi) * (albedo(wo) / std::abs(wi.z));
            const Rgb backward = bsdf.eval(wi, wo) * (albedo(wi) / std::abs(wo.z));
            const bool refraction = wo.z * wi.z < 0.0f;
            const float nO = wo.z > 0.0f ? 1.0f : 1.5f, nI = wi.z > 0.0f ? 1.0f : 1.5f;
            const float scale = refraction ? (nI * nI) / (nO * nO) : 1.0f;
            if (refraction && forward.x > 0.0f) ++refractions;
            if (std::abs(albedo(wo) - albedo(wi)) > 1e-3f) ++uneven;
            // Near the critical angle 1 - F cancels to a few digits: an absolute floor of 1e-6.
            for (int c = 0; c < 3; ++c)
                ASSERT_LE(std::abs(forward[c] * scale - backward[c]),
                          1e-4f * std::max(forward[c] * scale, backward[c]) + 1e-6f)
                    << roughness << " " << k << " " << forward[c] << " " << backward[c];
        }
        EXPECT_GT(refractions, 300);
        // The pairs whose compensations differ, where the check above has something to undo.
        EXPECT_GT(uneven, 1000);
    }
}

// The furnace of a transmitting surface conserves L / n^2: a refraction's weight counts eta^2
// times. With the energy compensation clear glass returns everything at every roughness, from
// outside and from inside, where single scattering lost up to 58% (roughness 1, leaving at normal
// incidence). Measured with 2^17 samples each (figures printed): within 0.74% everywhere, the
// worst at roughness 1 leaving at normal incidence (standard error there 0.3%, the table's 0.35%).
TEST(PrincipledTransmission, FurnaceOfClearGlassReturnsEverything) {
    const int n = 1 << 17;
    unsigned seed = 20;
    for (const float ior : {1.33f, 1.5f, 2.0f})
        for (const float roughness : {0.0f, 0.3f, 0.7f, 1.0f})
            for (const double theta : {0.0, 45.0, 80.0})
                for (const float side : {1.0f, -1.0f}) {
                    SCOPED_TRACE(testing::Message() << "ior " << ior << ", roughness " << roughness << ", theta_o "
                                                    << theta << ", side " << side);
                    PrincipledParameters p = glass(roughness);
                    p.ior = ior;
                    const PrincipledBsdf bsdf(p);
                    Vec3f wo = test::direction(theta, 20);
                    wo.z *= side;
                    test::RandomDirections random(seed++);
                    const float eta = etaOfRefraction(wo, ior);
                    double sum = 0.0, sumSq = 0.0;
                    for (int k = 0; k < n; ++k) {
                        const auto s = bsdf.sample(wo, random.next1D(), random.next2D());
                        if (!s) continue;
                        const double w = double(s->weight.x) * (s->isTransmission ? eta * eta : 1.0f);
                        sum += w;
                        sumSq += w * w;
                    }
                    const double mean = sum / n, stdError = std::sqrt(std::max(0.0, sumSq / n - mean * mean) / n);
                    std::printf("clear glass furnace: ior %.2f roughness %.1f theta_o %2.0f %s: %.4f +- %.4f\n", ior,
                                roughness, theta, side > 0 ? "entering" : "leaving ", mean, stdError);
                    if (roughness == 0.0f) {
                        EXPECT_NEAR(mean, 1.0, 1e-6);
                    } else {
                        EXPECT_LT(stdError, 0.004);
                        EXPECT_NEAR(mean, 1.0, 0.01);
                    }
                }
}

TEST(PrincipledTransmission, TransmittingPrincipledMaterialIsShadedAsGlass) {
    PrincipledMaterial principled;
    principled.parameters = glass(0.3f);
    Material m{"glass", principled};
    EXPECT_TRUE(m.isDielectric());
    std::get<PrincipledMaterial>(m.model).parameters.transmission = 0.0f;
    EXPECT_FALSE(m.isDielectric());
}

}  // namespace
}  // namespace versor
