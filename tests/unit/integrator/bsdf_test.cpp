// Properties every BSDF must have, checked through the Bsdf variant for each type: sample(),
// pdf() and eval() agree, reciprocity, and no NaN at the edge cases (grazing, normal).
#include "renderer/integrator/bsdf.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/unit/integrator/bsdf_test_util.h"

namespace versor {
namespace {

using test::RandomDirections;
using test::relativeDifference;

struct Named {
    std::string name;
    Bsdf bsdf;
};

std::vector<Named> roster() {
    return {
        {"diffuse", DiffuseBsdf({0.8f, 0.5f, 0.2f})},
        {"conductor r=0.05", RoughConductorBsdf({0.9f, 0.6f, 0.3f}, 0.05f)},
        {"conductor r=0.3", RoughConductorBsdf({0.9f, 0.6f, 0.3f}, 0.3f)},
        {"conductor r=1", RoughConductorBsdf({0.9f, 0.6f, 0.3f}, 1.0f)},
        {"conductor r=0.002 (clamped alpha)", RoughConductorBsdf({1.0f, 1.0f, 1.0f}, 0.002f)},
        {"mirror", RoughConductorBsdf({0.9f, 0.6f, 0.3f}, 0.0f)},
        {"glass 1.5", SmoothDielectricBsdf(1.5f)},
        {"glass 0.7", SmoothDielectricBsdf(0.7f)},
        {"glass 1.0", SmoothDielectricBsdf(1.0f)},
    };
}

bool isFiniteRgb(const Rgb& c) { return isFinite(c); }

TEST(Bsdf, SampledPdfEqualsPdfAndWeightEqualsEvalOverPdf) {
    RandomDirections random(101);
    for (const Named& b : roster()) {
        int nonDelta = 0;
        for (int n = 0; n < 20000; ++n) {
            const Vec3f wo = random.next();
            const auto s = b.bsdf.sample(wo, random.next1D(), random.next2D());
            if (!s) continue;
            EXPECT_NEAR(length(s->wi), 1.0f, 1e-5f) << b.name;
            if (s->isDelta) {
                EXPECT_TRUE(b.bsdf.flags().hasDelta) << b.name;
                EXPECT_EQ(b.bsdf.pdf(wo, s->wi), 0.0f) << b.name;
                EXPECT_TRUE(isBlack(b.bsdf.eval(wo, s->wi))) << b.name;
                continue;
            }
            ++nonDelta;
            // MIS needs the very same density from sample() and pdf(), not merely a close one.
            ASSERT_EQ(s->pdf, b.bsdf.pdf(wo, s->wi)) << b.name;
            const Rgb f = b.bsdf.eval(wo, s->wi);
            for (int c = 0; c < 3; ++c)
                ASSERT_LT(relativeDifference(s->weight[c], f[c] / s->pdf), 2e-6) << b.name << " channel " << c;
            EXPECT_EQ(s->isTransmission, wo.z * s->wi.z < 0.0f) << b.name;
        }
        EXPECT_EQ(nonDelta > 0, b.bsdf.flags().hasNonDelta) << b.name;
    }
}

TEST(Bsdf, IsReciprocal) {
    RandomDirections random(202);
    for (const Named& b : roster()) {
        for (int n = 0; n < 5000; ++n) {
            const Vec3f wo = random.next(), wi = random.next();
            // eval carries |cos theta_i|; f itself must be symmetric.
            const Rgb f1 = b.bsdf.eval(wo, wi) / std::abs(wi.z), f2 = b.bsdf.eval(wi, wo) / std::abs(wo.z);
            for (int c = 0; c < 3; ++c) ASSERT_LT(relativeDifference(f1[c], f2[c]), 1e-5) << b.name;
        }
    }
}

TEST(Bsdf, EdgeDirectionsGiveNoNaNOrInfinity) {
    const Vec3f normal{0.0f, 0.0f, 1.0f}, below{0.0f, 0.0f, -1.0f}, grazing{1.0f, 0.0f, 0.0f};
    const Vec3f nearGrazing = normalize(Vec3f{1.0f, 0.0f, 1e-7f}), diagonal = normalize(Vec3f{0.6f, -0.8f, 0.0f});
    const std::vector<Vec3f> dirs = {
        normal, below, grazing, nearGrazing, diagonal, -nearGrazing, test::direction(30, 40)};
    const std::vector<Vec2f> us = {
        {0.0f, 0.0f}, {0.5f, 0.5f}, {0.999999f, 0.999999f}, {0.0f, 0.999999f}, {0.25f, 0.75f}};
    for (const Named& b : roster()) {
        for (const Vec3f& wo : dirs) {
            for (const Vec3f& wi : dirs) {
                EXPECT_TRUE(isFiniteRgb(b.bsdf.eval(wo, wi))) << b.name;
                EXPECT_TRUE(std::isfinite(b.bsdf.pdf(wo, wi))) << b.name;
            }
            for (const Vec2f& u : us) {
                for (float u1 : {0.0f, 0.5f, 0.999999f}) {
                    const auto s = b.bsdf.sample(wo, u1, u);
                    if (!s) continue;
                    EXPECT_TRUE(isFinite(s->wi) && isFiniteRgb(s->weight) && std::isfinite(s->pdf)) << b.name;
                    EXPECT_GT(s->pdf, 0.0f) << b.name;
                }
            }
        }
        // A direction in the tangent plane has no side: nothing is sampled from it.
        EXPECT_FALSE(b.bsdf.sample(grazing, 0.5f, {0.5f, 0.5f})) << b.name;
    }
}

TEST(Bsdf, OnlyBsdfsThatSayTheyUseTheLobeSampleDependOnIt) {
    // The path tracer skips drawing u1 for BSDFs whose flags say they ignore it.
    RandomDirections random(103);
    for (const Named& b : roster()) {
        bool depends = false;
        for (int n = 0; n < 2000; ++n) {
            const Vec3f wo = random.next();
            const Vec2f u2 = random.next2D();
            const float u1 = random.next1D();
            const auto a = b.bsdf.sample(wo, u1, u2), c = b.bsdf.sample(wo, 1.0f - u1, u2);
            if (a.has_value() != c.has_value() || (a && (a->wi != c->wi || a->weight != c->weight))) depends = true;
        }
        // Index-matched glass (1.0) never reflects, so it may ignore u1 although it uses it.
        if (!b.bsdf.flags().usesLobeSample) {
            EXPECT_FALSE(depends) << b.name;
        }
        if (b.name == "glass 1.5") {
            EXPECT_TRUE(depends) << "the test cannot see a dependence";
        }
    }
}

TEST(Bsdf, DispatchesFlagsAndAlbedoToTheWrappedType) {
    const Bsdf diffuse = DiffuseBsdf({0.1f, 0.2f, 0.3f});
    EXPECT_EQ(diffuse.albedo(), (Rgb{0.1f, 0.2f, 0.3f}));
    EXPECT_TRUE(diffuse.flags().hasNonDelta && !diffuse.flags().hasDelta);
    EXPECT_TRUE(std::holds_alternative<DiffuseBsdf>(diffuse.variant()));
    const Bsdf metal = RoughConductorBsdf({0.9f, 0.8f, 0.7f}, 0.5f);
    EXPECT_EQ(metal.albedo(), (Rgb{0.9f, 0.8f, 0.7f}));
    EXPECT_TRUE(metal.flags().hasNonDelta && !metal.flags().hasDelta);
    const Bsdf mirror = RoughConductorBsdf({0.9f, 0.8f, 0.7f}, 0.0f);
    EXPECT_TRUE(mirror.flags().hasDelta && !mirror.flags().hasNonDelta);
    const Bsdf glass = SmoothDielectricBsdf(1.33f);
    EXPECT_EQ(glass.albedo(), (Rgb{1.0f, 1.0f, 1.0f}));
    EXPECT_TRUE(glass.flags().hasDelta && !glass.flags().hasNonDelta);
    EXPECT_EQ(std::get<SmoothDielectricBsdf>(glass.variant()).ior(), 1.33f);
}

}  // namespace
}  // namespace versor
