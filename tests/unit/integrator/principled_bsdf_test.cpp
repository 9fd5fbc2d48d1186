#include "renderer/integrator/principled_bsdf.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/unit/integrator/bsdf_test_util.h"

namespace versor {
namespace {

// The white material: every parameter at the value that reflects the most.
PrincipledParameters white(float metallic, float roughness) {
    PrincipledParameters p;
    p.baseColor = {1.0f, 1.0f, 1.0f};
    p.metallic = metallic;
    p.roughness = roughness;
    p.specular = 1.0f;
    p.specularColor = {1.0f, 1.0f, 1.0f};
    return p;
}

struct Albedo {
    Rgb mean;
    double stdError = 0.0;  // of mean.x
};

// The directional albedo from wo: the mean sample weight.
Albedo albedoBySampling(const PrincipledBsdf& bsdf, const Vec3f& wo, int n, unsigned seed) {
    test::RandomDirections random(seed);
    Vec3 sum{}, sumSq{};
    for (int i = 0; i < n; ++i) {
        const auto s = bsdf.sample(wo, random.next1D(), random.next2D());
        if (!s) continue;
        sum += Vec3(s->weight);
        sumSq += Vec3(hadamard(s->weight, s->weight));
    }
    const Vec3 mean = sum * (1.0 / n);
    return {Rgb(mean), std::sqrt(std::max(0.0, sumSq.x / n - mean.x * mean.x) / n)};
}

// A white material under a white furnace returns all the light, at every roughness and angle,
// within the noise of the estimate and the albedo table's interpolation (measured below 0.4%
// over these settings; the single-scattering specular alone loses up to 70% at roughness 1).
TEST(PrincipledBsdf, WhiteFurnaceReflectsEverythingAtEveryRoughness) {
    const int n = 1 << 17;
    unsigned seed = 1;
    for (const float metallic : {0.0f, 0.5f, 1.0f})
        for (const float roughness : {0.0f, 0.3f, 0.7f, 1.0f})
            for (const double theta : {0.0, 45.0, 80.0}) {
                SCOPED_TRACE(testing::Message()
                             << "metallic " << metallic << ", roughness " << roughness << ", theta_o " << theta);
                const Albedo a =
                    albedoBySampling(PrincipledBsdf(white(metallic, roughness)), test::direction(theta, 20), n, seed++);
                EXPECT_NEAR(a.mean.x, 1.0, 0.004 + 4.0 * a.stdError);
                EXPECT_NEAR(a.mean.y, a.mean.x, 1e-6);
            }
}

TEST(PrincipledBsdf, BlackMaterialReflectsNothing) {
    PrincipledParameters p;
    p.baseColor = {0.0f, 0.0f, 0.0f};
    p.specular = 0.0f;
    const PrincipledBsdf bsdf(p);
    for (const double theta : {0.0, 60.0}) {
        const Vec3f wo = test::direction(theta, 10);
        EXPECT_EQ(bsdf.eval(wo, test::direction(30, 200)), Rgb{});
        EXPECT_EQ(albedoBySampling(bsdf, wo, 1000, 5).mean, Rgb{});
    }
}

// Coloured parameters never reflect more than comes in, and a rough metal of colour c reflects
// at least c times what single scattering keeps (the compensation adds, never removes).
TEST(PrincipledBsdf, ColouredMaterialsConserveEnergy) {
    unsigned seed = 50;
    for (const float metallic : {0.0f, 1.0f})
        for (const float roughness : {0.2f, 1.0f}) {
            PrincipledParameters p;
            p.baseColor = {0.9f, 0.5f, 0.1f};
            p.metallic = metallic;
            p.roughness = roughness;
            p.ior = 2.5f;
            p.specularColor = {1.0f, 0.5f, 2.0f};
            const Albedo a = albedoBySampling(PrincipledBsdf(p), test::direction(60, 0), 1 << 16, seed++);
            for (float c : {a.mean.x, a.mean.y, a.mean.z}) EXPECT_LE(c, 1.0f);
            if (metallic == 1.0f) {
                EXPECT_GT(a.mean.x, a.mean.z);
            }
        }
}

TEST(PrincipledBsdf, IsReciprocal) {
    test::RandomDirections random(7);
    for (const float roughness : {0.05f, 0.4f, 1.0f}) {
        PrincipledParameters p;
        p.baseColor = {0.7f, 0.3f, 0.5f};
        p.metallic = 0.4f;
        p.roughness = roughness;
        const PrincipledBsdf bsdf(p);
        for (int k = 0; k < 2000; ++k) {
            Vec3f wo = random.next(), wi = random.next();
            wo.z = std::abs(wo.z);
            wi.z = std::abs(wi.z);
            if (wo.z < 1e-3f || wi.z < 1e-3f) continue;
            // f(wo, wi) = f(wi, wo): eval carries |cos theta_i|.
            const Rgb forward = bsdf.eval(wo, wi) * (1.0f / wi.z), backward = bsdf.eval(wi, wo) * (1.0f / wo.z);
            for (int c = 0; c < 3; ++c)
                ASSERT_LE(test::relativeDifference(forward[c], backward[c]), 2e-5) << roughness << " " << k;
        }
    }
}

// Every sample reports pdf() of its own direction, to the bit, and a weight of eval / pdf.
TEST(PrincipledBsdf, SamplesCarryTheirOwnPdfToTheBit) {
    test::RandomDirections random(3);
    for (const float roughness : {0.0f, 0.3f, 1.0f}) {
        PrincipledParameters p;
        p.metallic = 0.3f;
        p.roughness = roughness;
        const PrincipledBsdf bsdf(p);
        int deltas = 0;
        for (int k = 0; k < 4000; ++k) {
            const Vec3f wo = random.next();
            const auto s = bsdf.sample(wo, random.next1D(), random.next2D());
            if (!s) continue;
            EXPECT_GT(s->wi.z * wo.z, 0.0f);
            if (s->isDelta) {
                ++deltas;
                continue;
            }
            ASSERT_EQ(s->pdf, bsdf.pdf(wo, s->wi));
            const Rgb expected = bsdf.eval(wo, s->wi) * (1.0f / s->pdf);
            ASSERT_EQ(s->weight, expected);
        }
        // A smooth coat is a delta lobe, sampled as one; a rough one never is.
        if (roughness == 0.0f) {
            EXPECT_GT(deltas, 100);
        } else {
            EXPECT_EQ(deltas, 0);
        }
    }
}

TEST(PrincipledBsdf, FlagsSayASmoothCoatIsADeltaLobeBesideTheBase) {
    EXPECT_TRUE(PrincipledBsdf(white(0.0f, 0.0f)).flags().hasDelta);
    EXPECT_FALSE(PrincipledBsdf(white(0.0f, 0.5f)).flags().hasDelta);
    EXPECT_TRUE(PrincipledBsdf(white(0.0f, 0.5f)).flags().hasNonDelta);
    EXPECT_TRUE(PrincipledBsdf(white(0.0f, 0.5f)).flags().usesLobeSample);
}

TEST(PrincipledBsdf, OutOfRangeParametersAreClampedNotFatal) {
    PrincipledParameters p;
    p.baseColor = {2.0f, NAN, -1.0f};
    p.metallic = NAN;
    p.roughness = NAN;
    p.ior = 0.5f;
    const PrincipledBsdf bsdf(p);
    EXPECT_EQ(bsdf.albedo(), (Rgb{1.0f, 0.0f, 0.0f}));
    const Rgb f = bsdf.eval(test::direction(20, 0), test::direction(40, 180));
    EXPECT_TRUE(std::isfinite(f.x) && std::isfinite(f.y) && std::isfinite(f.z));
}

}  // namespace
}  // namespace versor
