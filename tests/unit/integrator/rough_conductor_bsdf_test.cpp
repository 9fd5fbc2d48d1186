#include "renderer/integrator/rough_conductor_bsdf.h"

#include <gtest/gtest.h>

#include <cmath>

#include "renderer/core/error.h"
#include "renderer/integrator/fresnel.h"
#include "tests/unit/integrator/bsdf_test_util.h"

namespace versor {
namespace {

using test::integrateSphere;

// Quadrature resolution for the sphere integrals below. Measured: the pdf integral at normal
// incidence matches its closed form to <= 2.5e-4 at this resolution over r in [0.1, 1]; the
// error comes from the midpoint rule straddling the horizon, where reflected directions are
// cut off, and falls as 1/rings.
constexpr int kRings = 1000, kPhi = 1000;
constexpr double kQuadratureTolerance = 1e-3;

struct MonteCarlo {
    double acceptance = 0.0;      // fraction of samples that returned a direction
    double meanWeight = 0.0;      // E[weight.x], failures counting as 0
    double weightStdError = 0.0;  // standard error of meanWeight
};

MonteCarlo sampleMany(const RoughConductorBsdf& bsdf, const Vec3f& wo, int n, unsigned seed) {
    test::RandomDirections random(seed);
    double accepted = 0, sum = 0, sumSq = 0;
    for (int i = 0; i < n; ++i) {
        const auto s = bsdf.sample(wo, random.next1D(), random.next2D());
        if (!s) continue;
        accepted += 1;
        sum += s->weight.x;
        sumSq += double(s->weight.x) * s->weight.x;
    }
    const double mean = sum / n;
    return {accepted / n, mean, std::sqrt((sumSq / n - mean * mean) / n)};
}

Vec3f mirrorOf(const Vec3f& wo) { return {-wo.x, -wo.y, wo.z}; }

TEST(RoughConductorBsdf, PdfIntegratesToTheVisibleFractionAtNormalIncidence) {
    // At normal incidence wi = reflect(wo, h) falls below the horizon exactly when theta_h > 45
    // degrees, and for GGX P(tan^2 theta_h > 1) = alpha^2 / (1 + alpha^2) under D cos, so the
    // density sample() realises integrates to 1 / (1 + alpha^2): 1 up to that known loss.
    const Vec3f wo{0.0f, 0.0f, 1.0f};
    for (float r : {0.1f, 0.3f, 0.6f, 1.0f}) {
        const RoughConductorBsdf bsdf({1.0f, 1.0f, 1.0f}, r);
        const double total = integrateSphere([&](Vec3f wi) { return bsdf.pdf(wo, wi); }, wo, kRings, kPhi);
        const double a2 = double(bsdf.alpha()) * bsdf.alpha();
        EXPECT_NEAR(total, 1.0 / (1.0 + a2), kQuadratureTolerance) << "roughness " << r;
    }
}

TEST(RoughConductorBsdf, PdfAndEvalIntegralsMatchWhatSamplingDelivers) {
    // The pdf's integral is the probability that sample() returns a direction, and the integral
    // of eval (the directional albedo) is E[weight]. Both sides are estimated independently:
    // quadrature (tolerance above) against 1M seeded samples (4 standard errors).
    const int n = 1 << 20;
    unsigned seed = 1;
    for (float r : {0.1f, 0.4f, 1.0f}) {
        const RoughConductorBsdf bsdf({1.0f, 1.0f, 1.0f}, r);
        for (double theta : {45.0, 75.0}) {
            const Vec3f wo = test::direction(theta, 30);
            const MonteCarlo mc = sampleMany(bsdf, wo, n, seed++);
            const double pdfTotal =
                integrateSphere([&](Vec3f wi) { return bsdf.pdf(wo, wi); }, mirrorOf(wo), kRings, kPhi);
            const double acceptanceError = 4.0 * std::sqrt(mc.acceptance * (1.0 - mc.acceptance) / n);
            EXPECT_NEAR(pdfTotal, mc.acceptance, kQuadratureTolerance + acceptanceError)
                << "r " << r << " theta " << theta;
            const double albedo =
                integrateSphere([&](Vec3f wi) { return bsdf.eval(wo, wi).x; }, mirrorOf(wo), kRings, kPhi);
            EXPECT_NEAR(albedo, mc.meanWeight, kQuadratureTolerance + 4.0 * mc.weightStdError)
                << "r " << r << " theta " << theta;
        }
    }
}

TEST(RoughConductorBsdf, WhiteFurnaceAlbedoIsAtMostOneAndNearlyOneWhenSmooth) {
    const int n = 1 << 18;
    unsigned seed = 100;
    for (double theta : {0.0, 50.0, 85.0}) {
        const Vec3f wo = test::direction(theta, 0);
        // Low roughness: single scattering loses almost nothing (< 0.5% short of 1 here).
        const MonteCarlo smooth = sampleMany(RoughConductorBsdf({1.0f, 1.0f, 1.0f}, 0.1f), wo, n, seed++);
        EXPECT_LE(smooth.meanWeight, 1.0);
        EXPECT_GT(smooth.meanWeight, theta < 80.0 ? 0.999 : 0.99) << theta;
        // High roughness: the known energy loss of single-scattering GGX, never a gain.
        for (float r : {0.5f, 0.8f, 1.0f}) {
            const MonteCarlo rough = sampleMany(RoughConductorBsdf({1.0f, 1.0f, 1.0f}, r), wo, n, seed++);
            EXPECT_LE(rough.meanWeight, 1.0) << "r " << r << " theta " << theta;
            EXPECT_GT(rough.meanWeight, 0.0);
        }
    }
    // The closed form at alpha = 1, normal incidence: E = 2 (1/2 - ln(2)/2) = 1 - ln 2 (derived
    // from D cos = 1/pi and G2 = cos(2 theta_h) / cos^2(theta_h) over theta_h < 45 degrees).
    const MonteCarlo one = sampleMany(RoughConductorBsdf({1.0f, 1.0f, 1.0f}, 1.0f), {0.0f, 0.0f, 1.0f}, n, 7);
    EXPECT_NEAR(one.meanWeight, 1.0 - std::log(2.0), 4.0 * one.weightStdError);
}

TEST(RoughConductorBsdf, ZeroRoughnessIsAPerfectMirrorWithSchlickFresnel) {
    const Rgb f0{0.9f, 0.5f, 0.1f};
    const RoughConductorBsdf mirror(f0, 0.0f);
    EXPECT_TRUE(mirror.isMirror());
    for (const Vec3f wo : {test::direction(0, 0), test::direction(70, 45), test::direction(110, 300)}) {
        const auto s = mirror.sample(wo, 0.3f, {0.1f, 0.9f});
        ASSERT_TRUE(s.has_value());
        EXPECT_TRUE(s->isDelta);
        EXPECT_FALSE(s->isTransmission);
        EXPECT_EQ(s->wi, mirrorOf(wo));
        EXPECT_EQ(s->pdf, 1.0f);
        EXPECT_EQ(s->weight, fresnelSchlick(f0, std::abs(wo.z)));
        EXPECT_TRUE(isBlack(mirror.eval(wo, s->wi)));
    }
    // Schlick: F0 at normal incidence, white at grazing.
    EXPECT_EQ(fresnelSchlick(f0, 1.0f), f0);
    EXPECT_EQ(fresnelSchlick(f0, 0.0f), (Rgb{1.0f, 1.0f, 1.0f}));
}

TEST(RoughConductorBsdf, RoughnessMapsToAlphaSquaredWithAFloor) {
    EXPECT_FLOAT_EQ(RoughConductorBsdf({1, 1, 1}, 0.5f).alpha(), 0.25f);
    EXPECT_FLOAT_EQ(RoughConductorBsdf({1, 1, 1}, 1.0f).alpha(), 1.0f);
    EXPECT_FLOAT_EQ(RoughConductorBsdf({1, 1, 1}, 1e-3f).alpha(), RoughConductorBsdf::kMinAlpha);
    EXPECT_FALSE(RoughConductorBsdf({1, 1, 1}, 1e-3f).isMirror());
}

TEST(RoughConductorBsdf, ReflectsOnWhicheverSideWoIs) {
    const RoughConductorBsdf bsdf({0.8f, 0.8f, 0.8f}, 0.4f);
    const Vec3f up = test::direction(40, 10), down{up.x, up.y, -up.z};
    const Vec3f wiUp = test::direction(35, 200), wiDown{wiUp.x, wiUp.y, -wiUp.z};
    EXPECT_EQ(bsdf.eval(up, wiUp), bsdf.eval(down, wiDown));
    EXPECT_EQ(bsdf.pdf(up, wiUp), bsdf.pdf(down, wiDown));
    EXPECT_TRUE(isBlack(bsdf.eval(up, wiDown)));
    EXPECT_EQ(bsdf.pdf(up, wiDown), 0.0f);
    const auto s = bsdf.sample(down, 0.5f, {0.3f, 0.6f});
    ASSERT_TRUE(s.has_value());
    EXPECT_LT(s->wi.z, 0.0f);
}

TEST(RoughConductorBsdf, CheckRejectsParametersOutOfRangeAndConstructionClamps) {
    EXPECT_THROW(RoughConductorBsdf::checkParameters({1, 1, 1}, 1.5f), Error);
    EXPECT_THROW(RoughConductorBsdf::checkParameters({1, 1, 1}, -0.1f), Error);
    EXPECT_THROW(RoughConductorBsdf::checkParameters({1, 1, 1}, NAN), Error);
    EXPECT_THROW(RoughConductorBsdf::checkParameters({1.1f, 1, 1}, 0.5f), Error);
    EXPECT_NO_THROW(RoughConductorBsdf::checkParameters({1, 0, 0.5f}, 0.0f));
    try {
        RoughConductorBsdf::checkParameters({1, 1, 1}, 1.5f);
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("roughness must be in [0, 1], found 1.5"), std::string::npos) << e.what();
    }
    EXPECT_EQ(RoughConductorBsdf({1.5f, NAN, -1.0f}, 0.5f).albedo(), (Rgb{1.0f, 0.0f, 0.0f}));
    EXPECT_EQ(RoughConductorBsdf({1, 1, 1}, 3.0f).alpha(), 1.0f);
    EXPECT_EQ(RoughConductorBsdf({1, 1, 1}, NAN).alpha(), 1.0f);
    EXPECT_TRUE(RoughConductorBsdf({1, 1, 1}, -0.5f).isMirror());
}

}  // namespace
}  // namespace versor
