// Chi-square tests of BSDF sampling against each BSDF's pdf (tests/unit/sampling/chi_square.h),
// for every material at several incident angles and roughnesses, each with a self-check that the
// same samples reject a deliberately wrong density. Smooth glass has only delta lobes, so what
// is tested there is how often it chooses to reflect: the exact Fresnel reflectance.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

#include "renderer/integrator/diffuse_bsdf.h"
#include "renderer/integrator/fresnel.h"
#include "renderer/integrator/ggx_distribution.h"
#include "renderer/integrator/principled_bsdf.h"
#include "renderer/integrator/rough_conductor_bsdf.h"
#include "renderer/integrator/smooth_dielectric_bsdf.h"
#include "tests/unit/sampling/chi_square.h"

namespace versor {
namespace {

constexpr std::size_t kSamples = 400000;

// The unit direction at polar angle thetaDegrees from +z, azimuth 30 degrees (off the axes, so
// no symmetry of the grid hides an error).
Vec3f incident(double thetaDegrees) {
    const double t = thetaDegrees * std::numbers::pi / 180.0, p = std::numbers::pi / 6.0;
    return Vec3f(Vec3{std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t)});
}

template <typename B>
chi_square::Sampler bsdfSampler(const B& bsdf, const Vec3f& wo) {
    return [bsdf, wo](const Vec2f& u) -> std::optional<Vec3f> {
        const std::optional<BsdfSample> s = bsdf.sample(wo, 0.5f, u);
        if (!s) return std::nullopt;
        return s->wi;
    };
}

// The pdf a sample reports must be the pdf() of its direction (MIS weighs with both).
template <typename B>
void expectSamplePdfsMatch(const B& bsdf, const Vec3f& wo) {
    std::mt19937 engine(99);
    std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
    for (int i = 0; i < 1000; ++i) {
        const std::optional<BsdfSample> s = bsdf.sample(wo, 0.5f, {uniform(engine), uniform(engine)});
        if (!s) continue;
        ASSERT_NEAR(s->pdf, bsdf.pdf(wo, s->wi), 1e-4f * bsdf.pdf(wo, s->wi));
    }
}

TEST(BsdfChiSquare, DiffuseSamplingMatchesItsPdfOnBothSides) {
    const DiffuseBsdf bsdf(Rgb{0.5f, 0.6f, 0.7f});
    std::uint32_t seed = 1;
    for (const Vec3f wo : {incident(30.0), -incident(70.0)}) {
        expectSamplePdfsMatch(bsdf, wo);
        const chi_square::Grid grid{{0.0f, 0.0f, wo.z > 0.0f ? 1.0f : -1.0f}};
        const chi_square::Histogram h = chi_square::sampleHistogram(bsdfSampler(bsdf, wo), grid, kSamples, seed++);
        const chi_square::Outcome right = chi_square::test(h, [&](const Vec3f& wi) { return bsdf.pdf(wo, wi); });
        EXPECT_FALSE(right.rejected()) << right.describe();
        EXPECT_NEAR(right.integral, 1.0, 1e-3);
        // Self-check: uniform over the hemisphere, a cosine factor short, must be rejected.
        const chi_square::Outcome wrong =
            chi_square::test(h, [&](const Vec3f& wi) { return wo.z * wi.z > 0.0f ? 0.5 * std::numbers::inv_pi : 0.0; });
        EXPECT_TRUE(wrong.rejected()) << wrong.describe();
    }
}

TEST(BsdfChiSquare, RoughConductorSamplingMatchesItsPdfAtEachRoughnessAndAngle) {
    std::uint32_t seed = 10;
    for (const float roughness : {0.2f, 0.5f, 1.0f})
        for (const double thetaDegrees : {0.0, 45.0, 80.0}) {
            SCOPED_TRACE(testing::Message() << "roughness " << roughness << ", theta_o " << thetaDegrees);
            const RoughConductorBsdf bsdf(Rgb{0.9f, 0.6f, 0.3f}, roughness);
            const Vec3f wo = incident(thetaDegrees);
            expectSamplePdfsMatch(bsdf, wo);
            // Rings around the mirror direction, the axis of the lobe.
            const chi_square::Grid grid{{-wo.x, -wo.y, wo.z}};
            const chi_square::Histogram h = chi_square::sampleHistogram(bsdfSampler(bsdf, wo), grid, kSamples, seed++);
            const chi_square::Outcome right = chi_square::test(h, [&](const Vec3f& wi) { return bsdf.pdf(wo, wi); });
            EXPECT_FALSE(right.rejected()) << right.describe();
            EXPECT_LE(right.integral, 1.0 + 1e-3);
            // Self-check: the density of a lobe 10% wider (alpha 1.1 times the BSDF's, as a
            // roughness mapped to alpha wrongly would give) must be rejected.
            const GgxDistribution wider(1.1f * bsdf.alpha());
            const chi_square::Outcome wrong = chi_square::test(h, [&](const Vec3f& wi) -> double {
                if (!(wi.z > 0.0f)) return 0.0;
                return wider.maskingG1(wo) * wider.density(normalize(wo + wi)) / (4.0f * wo.z);
            });
            EXPECT_TRUE(wrong.rejected()) << wrong.describe();
        }
}

// The principled BSDF samples a mixture of lobes, chosen by u1: its non-delta samples (with a
// smooth coat, the mirror lobe is declined here) must follow pdf(), whose integral is then the
// probability of the non-delta lobes.
TEST(BsdfChiSquare, PrincipledSamplingMatchesItsPdfAtEachRoughnessAndAngle) {
    std::uint32_t seed = 40;
    for (const float roughness : {0.0f, 0.3f, 1.0f})
        for (const double thetaDegrees : {0.0, 60.0, 85.0}) {
            SCOPED_TRACE(testing::Message() << "roughness " << roughness << ", theta_o " << thetaDegrees);
            PrincipledParameters p;
            p.baseColor = {0.8f, 0.5f, 0.2f};
            p.metallic = 0.3f;
            p.roughness = roughness;
            const PrincipledBsdf bsdf(p);
            const Vec3f wo = incident(thetaDegrees);
            std::mt19937 lobe(seed);
            std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
            const chi_square::Sampler sampler = [&](const Vec2f& u) -> std::optional<Vec3f> {
                const std::optional<BsdfSample> s = bsdf.sample(wo, uniform(lobe), u);
                if (!s || s->isDelta) return std::nullopt;
                return s->wi;
            };
            const chi_square::Grid grid{{-wo.x, -wo.y, wo.z}};
            const chi_square::Histogram h = chi_square::sampleHistogram(sampler, grid, kSamples, seed++);
            const chi_square::Outcome right = chi_square::test(h, [&](const Vec3f& wi) { return bsdf.pdf(wo, wi); });
            EXPECT_FALSE(right.rejected()) << right.describe();
            EXPECT_NEAR(right.integral, 1.0 - double(h.declined) / double(h.total), 5e-3);
            // Self-check: the cosine lobe alone, the specular lobe's share left out, is rejected.
            const chi_square::Outcome wrong =
                chi_square::test(h, [&](const Vec3f& wi) { return wi.z > 0.0f ? wi.z * std::numbers::inv_pi : 0.0; });
            EXPECT_TRUE(wrong.rejected()) << wrong.describe();
        }
}

// A transmitting principled material (a rough interface beside the specular and the base) from
// outside (entering) and inside (leaving): every sample, reflected or refracted, follows pdf().
// The grid's pole is the macro-surface's refraction of wo, or its mirror beyond the critical
// angle.
TEST(BsdfChiSquare, PrincipledTransmissionSamplingMatchesItsPdfFromBothSides) {
    std::uint32_t seed = 60;
    for (const float roughness : {0.3f, 0.7f})
        for (const double thetaDegrees : {30.0, 65.0})
            for (const float side : {1.0f, -1.0f}) {
                SCOPED_TRACE(testing::Message() << "roughness " << roughness << ", theta_o " << thetaDegrees
                                                << (side > 0.0f ? ", entering" : ", leaving"));
                const auto material = [&](float ior) {
                    PrincipledParameters p;
                    p.baseColor = {0.9f, 0.7f, 0.4f};
                    p.roughness = roughness;
                    p.ior = ior;
                    p.transmission = 0.8f;
                    return PrincipledBsdf(p);
                };
                const PrincipledBsdf bsdf = material(1.5f);
                Vec3f wo = incident(thetaDegrees);
                wo.z *= side;
                std::mt19937 lobe(seed);
                std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
                const chi_square::Sampler sampler = [&](const Vec2f& u) -> std::optional<Vec3f> {
                    const std::optional<BsdfSample> s = bsdf.sample(wo, uniform(lobe), u);
                    if (!s) return std::nullopt;
                    return s->wi;
                };
                const float eta = side > 0.0f ? 1.5f : 1.0f / 1.5f;
                const DielectricFresnel fresnel = dielectricFresnel(std::abs(wo.z), eta);
                const Vec3f pole = fresnel.reflectance < 1.0f
                                       ? Vec3f{-wo.x / eta, -wo.y / eta, -side * fresnel.cosThetaT}
                                       : Vec3f{-wo.x, -wo.y, wo.z};
                const chi_square::Grid grid{normalize(pole)};
                const chi_square::Histogram h = chi_square::sampleHistogram(sampler, grid, kSamples, seed++);
                const chi_square::Outcome right =
                    chi_square::test(h, [&](const Vec3f& wi) { return bsdf.pdf(wo, wi); });
                EXPECT_FALSE(right.rejected()) << right.describe();
                EXPECT_NEAR(right.integral, 1.0 - double(h.declined) / double(h.total), 5e-3);
                // Self-check: the density of an interface of ior 1.3 must be rejected.
                const PrincipledBsdf wrongIor = material(1.3f);
                const chi_square::Outcome wrong =
                    chi_square::test(h, [&](const Vec3f& wi) { return wrongIor.pdf(wo, wi); });
                EXPECT_TRUE(wrong.rejected()) << wrong.describe();
            }
}

// A clear coat over a rough principled base: the coat's lobe, chosen by its albedo at wo, and
// the base's lobes follow pdf() together.
TEST(BsdfChiSquare, PrincipledClearcoatSamplingMatchesItsPdf) {
    std::uint32_t seed = 80;
    for (const float coatRoughness : {0.1f, 0.5f})
        for (const double thetaDegrees : {20.0, 70.0}) {
            SCOPED_TRACE(testing::Message() << "coat roughness " << coatRoughness << ", theta_o " << thetaDegrees);
            const auto material = [&](float clearcoat) {
                PrincipledParameters p;
                p.baseColor = {0.2f, 0.3f, 0.8f};
                p.roughness = 0.6f;
                p.clearcoat = clearcoat;
                p.clearcoatRoughness = coatRoughness;
                return PrincipledBsdf(p);
            };
            const PrincipledBsdf bsdf = material(1.0f);
            const Vec3f wo = incident(thetaDegrees);
            std::mt19937 lobe(seed);
            std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
            const chi_square::Sampler sampler = [&](const Vec2f& u) -> std::optional<Vec3f> {
                const std::optional<BsdfSample> s = bsdf.sample(wo, uniform(lobe), u);
                if (!s) return std::nullopt;
                return s->wi;
            };
            const chi_square::Grid grid{{-wo.x, -wo.y, wo.z}};
            const chi_square::Histogram h = chi_square::sampleHistogram(sampler, grid, kSamples, seed++);
            const chi_square::Outcome right = chi_square::test(h, [&](const Vec3f& wi) { return bsdf.pdf(wo, wi); });
            EXPECT_FALSE(right.rejected()) << right.describe();
            EXPECT_NEAR(right.integral, 1.0 - double(h.declined) / double(h.total), 5e-3);
            // Self-check: the density without the coat's lobe must be rejected.
            const PrincipledBsdf uncoated = material(0.0f);
            const chi_square::Outcome wrong =
                chi_square::test(h, [&](const Vec3f& wi) { return uncoated.pdf(wo, wi); });
            EXPECT_TRUE(wrong.rejected()) << wrong.describe();
        }
}

TEST(BsdfChiSquare, SmoothDielectricChoosesReflectionWithTheFresnelReflectance) {
    std::mt19937 engine(30);
    std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
    for (const float ior : {1.5f, 1.0f / 1.33f})
        for (const double thetaDegrees : {10.0, 45.0, 75.0}) {
            SCOPED_TRACE(testing::Message() << "ior " << ior << ", theta_o " << thetaDegrees);
            const SmoothDielectricBsdf bsdf(ior);
            const Vec3f wo = incident(thetaDegrees);
            const float reflectance = dielectricFresnel(wo.z, ior).reflectance;
            double reflected = 0.0;
            for (std::size_t i = 0; i < kSamples; ++i) {
                const std::optional<BsdfSample> s = bsdf.sample(wo, uniform(engine), {0.5f, 0.5f});
                ASSERT_TRUE(s && s->isDelta);
                ASSERT_EQ(s->pdf, s->isTransmission ? 1.0f - reflectance : reflectance);
                if (!s->isTransmission) reflected += 1.0;
            }
            const std::vector<double> observed{reflected, double(kSamples) - reflected};
            const auto expectedFor = [&](double f) { return std::vector<double>{f * kSamples, (1.0 - f) * kSamples}; };
            const chi_square::Outcome right = chi_square::testCounts(observed, expectedFor(reflectance));
            EXPECT_FALSE(right.rejected()) << right.describe();
            // Self-check: Schlick's approximation of the reflectance must be rejected. At 45
            // degrees it is 16% off (0.042 for 0.050 into glass, 0.143 for 0.134 out of water);
            // near normal incidence both are ((n - 1) / (n + 1))^2 and beyond the critical angle
            // both are 1, so no test could tell them apart there.
            if (thetaDegrees == 45.0) {
                const double r0 = std::pow((ior - 1.0) / (ior + 1.0), 2.0);
                const double cosine = ior > 1.0f ? wo.z : dielectricFresnel(wo.z, ior).cosThetaT;
                const double schlick = r0 + (1.0 - r0) * std::pow(1.0 - cosine, 5.0);
                const chi_square::Outcome wrong = chi_square::testCounts(observed, expectedFor(schlick));
                EXPECT_TRUE(wrong.rejected())
                    << wrong.describe() << " (Schlick " << schlick << ", exact " << reflectance << ")";
            }
        }
}

}  // namespace
}  // namespace versor
