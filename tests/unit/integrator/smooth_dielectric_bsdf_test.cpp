#include "renderer/integrator/smooth_dielectric_bsdf.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "renderer/core/error.h"
#include "renderer/integrator/fresnel.h"
#include "tests/unit/integrator/bsdf_test_util.h"

namespace versor {
namespace {

// Transmittance by its own formula (not 1 - R): the transmitted power fraction
// T = (eta cos_t / cos_i) (t_par^2 + t_perp^2) / 2, t_perp = 2 cos_i / (cos_i + eta cos_t),
// t_par = 2 cos_i / (eta cos_i + cos_t). Energy conservation is R + T = 1.
double transmittance(double cosI, double eta) {
    const double sin2T = (1.0 - cosI * cosI) / (eta * eta);
    if (sin2T >= 1.0) return 0.0;
    const double cosT = std::sqrt(1.0 - sin2T);
    const double tPerp = 2.0 * cosI / (cosI + eta * cosT), tPar = 2.0 * cosI / (eta * cosI + cosT);
    return eta * cosT / cosI * 0.5 * (tPar * tPar + tPerp * tPerp);
}

TEST(SmoothDielectricBsdf, FresnelReflectanceAndTransmittanceSumToOne) {
    for (float eta : {1.5f, 1.33f, 2.4f, 1.0f / 1.5f, 0.9f}) {
        for (double theta = 0.5; theta < 90.0; theta += 3.0) {
            const double cosI = std::cos(theta * std::numbers::pi / 180.0);
            const DielectricFresnel f = dielectricFresnel(float(cosI), eta);
            EXPECT_GE(f.reflectance, 0.0f);
            EXPECT_LE(f.reflectance, 1.0f);
            EXPECT_NEAR(f.reflectance + transmittance(cosI, eta), 1.0, 2e-6) << "eta " << eta << " theta " << theta;
        }
    }
}

TEST(SmoothDielectricBsdf, FresnelMatchesKnownValues) {
    // Normal incidence: ((eta - 1) / (eta + 1))^2 = 0.04 for glass.
    EXPECT_NEAR(dielectricFresnel(1.0f, 1.5f).reflectance, 0.04f, 1e-7f);
    EXPECT_NEAR(dielectricFresnel(1.0f, 1.0f / 1.5f).reflectance, 0.04f, 1e-7f);
    // Brewster's angle tan(theta_B) = eta: the parallel part vanishes, R = r_perp^2 / 2.
    const double thetaB = std::atan(1.5), cosB = std::cos(thetaB), cosT = std::sin(thetaB);
    const double rPerp = (cosB - 1.5 * cosT) / (cosB + 1.5 * cosT);
    EXPECT_NEAR(dielectricFresnel(float(cosB), 1.5f).reflectance, 0.5 * rPerp * rPerp, 1e-6);
    // Grazing incidence reflects everything; eta = 1 reflects nothing.
    EXPECT_EQ(dielectricFresnel(0.0f, 1.5f).reflectance, 1.0f);
    EXPECT_EQ(dielectricFresnel(0.3f, 1.0f).reflectance, 0.0f);
}

TEST(SmoothDielectricBsdf, TotallyReflectsBeyondTheCriticalAngle) {
    const SmoothDielectricBsdf glass(1.5f);
    const double critical = std::asin(1.0 / 1.5) * 180.0 / std::numbers::pi;  // 41.8 degrees
    // From inside (wo.z < 0), just beyond the critical angle: every sample reflects, weight 1.
    for (double theta : {critical + 0.05, 60.0, 89.0}) {
        const Vec3f wo = test::direction(180.0 - theta, 20);
        for (float u1 : {0.0f, 0.5f, 0.999999f}) {
            const auto s = glass.sample(wo, u1, {});
            ASSERT_TRUE(s.has_value());
            EXPECT_FALSE(s->isTransmission) << theta;
            EXPECT_EQ(s->wi, (Vec3f{-wo.x, -wo.y, wo.z}));
            EXPECT_EQ(s->weight, (Rgb{1, 1, 1}));
            EXPECT_EQ(s->pdf, 1.0f);
        }
    }
    // Just inside the critical angle light still escapes.
    const auto escape = glass.sample(test::direction(180.0 - (critical - 0.5), 20), 0.999f, {});
    ASSERT_TRUE(escape.has_value());
    EXPECT_TRUE(escape->isTransmission);
    EXPECT_GT(escape->wi.z, 0.0f);
}

TEST(SmoothDielectricBsdf, RefractionObeysSnellsLaw) {
    for (float ior : {1.5f, 1.33f, 0.8f}) {
        const SmoothDielectricBsdf bsdf(ior);
        for (double theta : {0.0, 10.0, 35.0, 70.0, 110.0, 160.0, 179.0}) {
            const Vec3f wo = test::direction(theta, 75);
            const auto s = bsdf.sample(wo, 0.9999f, {});  // u1 above F: refraction unless TIR
            ASSERT_TRUE(s.has_value());
            const bool entering = wo.z > 0.0f;
            const double nO = entering ? 1.0 : ior, nI = entering ? ior : 1.0;
            const double sinO = std::hypot(wo.x, wo.y), sinI = std::hypot(s->wi.x, s->wi.y);
            if (nO * sinO / nI >= 1.0) {
                EXPECT_FALSE(s->isTransmission);
                continue;
            }
            ASSERT_TRUE(s->isTransmission) << ior << " " << theta;
            EXPECT_NEAR(length(s->wi), 1.0f, 1e-6f);
            EXPECT_LT(s->wi.z * wo.z, 0.0f);                            // the other side
            EXPECT_NEAR(nO * sinO, nI * sinI, 1e-6);                    // Snell
            EXPECT_NEAR(s->wi.x * wo.y - s->wi.y * wo.x, 0.0f, 1e-6f);  // plane of incidence
            EXPECT_LE(s->wi.x * wo.x + s->wi.y * wo.y, 0.0f);           // tangent part flips (away from wo)
            // Radiance scaling: (n_wo / n_wi)^2.
            EXPECT_FLOAT_EQ(s->weight.x, float((nO / nI) * (nO / nI)));
            // Reversibility: refracting the result again returns to wo.
            const auto back = bsdf.sample(s->wi, 0.9999f, {});
            ASSERT_TRUE(back.has_value() && back->isTransmission);
            EXPECT_LT(length(back->wi - wo), 2e-6f);
        }
    }
}

TEST(SmoothDielectricBsdf, ChoosesReflectionWithProbabilityF) {
    const SmoothDielectricBsdf glass(1.5f);
    const Vec3f wo = test::direction(70, 0);
    const float f = dielectricFresnel(wo.z, 1.5f).reflectance;
    const int n = 100000;
    int reflected = 0;
    for (int i = 0; i < n; ++i) {
        const auto s = glass.sample(wo, (i + 0.5f) / n, {});
        ASSERT_TRUE(s.has_value());
        if (!s->isTransmission) {
            ++reflected;
            EXPECT_FLOAT_EQ(s->pdf, f);
            EXPECT_EQ(s->weight, (Rgb{1, 1, 1}));
        } else {
            EXPECT_FLOAT_EQ(s->pdf, 1.0f - f);
        }
        EXPECT_TRUE(s->isDelta);
    }
    // Stratified u1: the count is F n up to the one stratum that straddles F.
    EXPECT_NEAR(double(reflected) / n, f, 1.0 / n + 1e-6);
    EXPECT_GT(f, 0.1f);  // 70 degrees reflects a visible fraction, so the test means something
}

TEST(SmoothDielectricBsdf, IndexOfOnePassesStraightThrough) {
    const SmoothDielectricBsdf air(1.0f);
    test::RandomDirections random(9);
    for (int i = 0; i < 1000; ++i) {
        const Vec3f wo = random.next();
        const auto s = air.sample(wo, random.next1D(), {});
        ASSERT_TRUE(s.has_value());
        EXPECT_EQ(s->wi, -wo);
        EXPECT_EQ(s->weight, (Rgb{1, 1, 1}));
        EXPECT_TRUE(s->isTransmission);
    }
}

TEST(SmoothDielectricBsdf, NormalIncidenceGoesStraightInAndGrazingGivesNothing) {
    const SmoothDielectricBsdf glass(1.5f);
    const auto in = glass.sample({0.0f, 0.0f, 1.0f}, 0.5f, {});
    ASSERT_TRUE(in.has_value());
    EXPECT_EQ(in->wi, (Vec3f{-0.0f, -0.0f, -1.0f}));
    EXPECT_FLOAT_EQ(in->weight.x, 1.0f / 2.25f);
    EXPECT_FLOAT_EQ(in->pdf, 0.96f);
    EXPECT_FALSE(glass.sample({1.0f, 0.0f, 0.0f}, 0.5f, {}).has_value());
    EXPECT_TRUE(isBlack(glass.eval({0, 0, 1}, {0, 0, -1})));
    EXPECT_EQ(glass.pdf({0, 0, 1}, {0, 0, -1}), 0.0f);
}

TEST(SmoothDielectricBsdf, CheckRejectsIndexOutsideTheRangeAndConstructionClamps) {
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    for (float bad : {0.0f, -1.5f, 1e-30f, 1000.0f, inf, nan}) EXPECT_THROW(SmoothDielectricBsdf::checkIor(bad), Error);
    EXPECT_NO_THROW(SmoothDielectricBsdf::checkIor(0.75f));
    EXPECT_NO_THROW(SmoothDielectricBsdf::checkIor(1.0f));
    // 1 / eta^2 would overflow float for eta = 1e-30: construction clamps into the range.
    EXPECT_EQ(SmoothDielectricBsdf(1e-30f).ior(), SmoothDielectricBsdf::kMinIor);
    EXPECT_EQ(SmoothDielectricBsdf(inf).ior(), SmoothDielectricBsdf::kMaxIor);
    EXPECT_EQ(SmoothDielectricBsdf(nan).ior(), 1.0f);
}

}  // namespace
}  // namespace versor
