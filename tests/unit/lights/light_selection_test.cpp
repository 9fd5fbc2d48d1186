// Per-shading-point light selection (LightSampler with few lights, LightBounds).
#include "renderer/lights/light_sampler.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <vector>

#include "tests/unit/lights/lights_test_support.h"

namespace versor {
namespace {

using lights_test::UniformRng;

const Rgb kWhite{1, 1, 1};

// A one-sided square facing down (-y) at y = 0.5, a two-sided triangle in the same plane, a
// point light above, a sun from above and a sky: one light of every kind.
LightSet mixedLights() {
    LightSet set;
    set.triangles = lights_test::squareEmitter(1.0f, 0.5f, {3, 2, 1}, false);
    set.triangles.push_back({{-1, 0.5f, 2}, {1, 0.5f, 2}, {0, 0.5f, 3}, {0.5f, 4, 0.5f}, true, 8, 0});
    set.pointLights.push_back(PointLight({0, 2, 0}, {10, 10, 10}));
    set.directionalLights.push_back(DirectionalLight({0, -1, 0}, {2, 2, 2}));
    set.environment = EnvironmentLight(Rgb{0.1f, 0.1f, 0.1f});
    set.sceneRadius = 3.0f;
    return set;
}

constexpr std::uint32_t kEnvironmentIndex = 5;

TEST(LightSampler, LocalProbabilitiesSumToOneAndMatchSampledFrequenciesAndPdfs) {
    const LightSampler sampler(mixedLights());
    ASSERT_TRUE(sampler.selectsLocally());
    std::uint32_t seed = 80;
    for (const auto& [p, n] :
         {std::pair{Vec3f{0.3f, 0, -0.2f}, Vec3f{0, 1, 0}}, std::pair{Vec3f{2, 0.2f, 2.5f}, Vec3f{}},
          std::pair{Vec3f{-0.5f, 0.4f, 0}, normalize(Vec3f{1, 1, 0})}}) {
        std::vector<double> expected;
        double sum = 0.0;
        for (std::size_t i = 0; i < sampler.lightCount(); ++i) {
            expected.push_back(sampler.selectionProbability(i, p, n));
            EXPECT_GT(expected.back(), 0.0) << "light " << i;
            sum += expected.back();
        }
        EXPECT_NEAR(sum, 1.0, 1e-6);
        std::vector<std::uint64_t> counts(sampler.lightCount());
        UniformRng rng(seed++);
        for (int i = 0; i < 200000; ++i) {
            const float u1 = rng.next();
            const std::optional<LightSample> s = sampler.sample(p, n, {u1, rng.next()});
            ASSERT_TRUE(s);
            ++counts[s->lightIndex];
            // The densities the path tracer looks up for the same point, normal and direction.
            if (s->isDelta)
                ASSERT_EQ(s->pdf, sampler.selectionProbability(s->lightIndex, p, n));
            else if (s->lightIndex == kEnvironmentIndex)
                ASSERT_EQ(s->pdf, sampler.pdfEnvironment(p, n, s->wi));
            else
                ASSERT_EQ(s->pdf, sampler.pdfAreaLight(s->lightIndex, p, n, s->lightPoint));
        }
        const lights_test::ChiSquare c = lights_test::chiSquare(counts, expected);
        EXPECT_EQ(c.degreesOfFreedom, 5u);
        EXPECT_LT(c.statistic, lights_test::chiSquareCritical(c.degreesOfFreedom));
    }
}

TEST(LightSampler, LightsBehindTheSurfaceGetProbabilityZero) {
    const LightSampler sampler(mixedLights());
    // Facing down, below every light: only the sky can reach the surface.
    const Vec3f p{0, 0, 0}, down{0, -1, 0};
    for (std::size_t i = 0; i < kEnvironmentIndex; ++i) EXPECT_EQ(sampler.selectionProbability(i, p, down), 0.0f) << i;
    EXPECT_EQ(sampler.selectionProbability(kEnvironmentIndex, p, down), 1.0f);
    EXPECT_EQ(sampler.pdfAreaLight(0, p, down, {0, 0.5f, 0}), 0.0f);
    UniformRng rng(81);
    for (int i = 0; i < 1000; ++i) {
        const float u1 = rng.next();
        const std::optional<LightSample> s = sampler.sample(p, down, {u1, rng.next()});
        ASSERT_TRUE(s);
        ASSERT_EQ(s->lightIndex, kEnvironmentIndex);
    }
    // Above the lights' plane, without a normal: the one-sided square shows its back and gets
    // nothing; the two-sided triangle still counts.
    const Vec3f above{0, 1, 0};
    EXPECT_EQ(sampler.selectionProbability(0, above, {}), 0.0f);
    EXPECT_EQ(sampler.selectionProbability(1, above, {}), 0.0f);
    EXPECT_GT(sampler.selectionProbability(2, above, {}), 0.0f);
    // A light that straddles the horizon is kept: a receiver tilted so that part of the square
    // is above it.
    EXPECT_GT(sampler.selectionProbability(0, {0, 0.4f, 0}, normalize(Vec3f{1, -1, 0})), 0.0f);
}

TEST(LightSampler, NearerAndBetterFacingLightsAreChosenMoreOften) {
    // Two equal squares; a receiver under the first sees it large and the second, higher up,
    // small and oblique. Selection by power alone would give each 1/2.
    LightSet set;
    set.triangles = lights_test::squareEmitter(0.5f, 1.0f, kWhite, false);
    for (EmissiveTriangle t : lights_test::squareEmitter(0.5f, 2.0f, kWhite, false)) {
        t.p0.x += 10.0f;
        t.p1.x += 10.0f;
        t.p2.x += 10.0f;
        t.instanceId = 9;
        set.triangles.push_back(t);
    }
    const LightSampler local(set);
    const LightSamplerSettings byPowerSettings{0, AreaLight::kDefaultMinSolidAngle};
    const LightSampler byPower(set, byPowerSettings);
    const Vec3f p{0, 0, 0}, up{0, 1, 0};
    const float nearShare = local.selectionProbability(0, p, up) + local.selectionProbability(1, p, up);
    EXPECT_GT(nearShare, 0.95f);
    EXPECT_FLOAT_EQ(byPower.selectionProbability(0, p, up) + byPower.selectionProbability(1, p, up), 0.5f);
}

TEST(LightSampler, OneFlatEmitterIsChosenByPower) {
    // The two triangles of a rectangle lamp: local selection would add cost, not information.
    LightSet set;
    set.triangles = lights_test::squareEmitter(0.5f, 1.0f, kWhite, false);
    EXPECT_FALSE(LightSampler(set).selectsLocally());
    set.triangles[1].p2.y += 0.5f;  // no longer flat
    EXPECT_TRUE(LightSampler(set).selectsLocally());
}

TEST(LightSampler, ManyLightsAreChosenByPower) {
    LightSet set;
    for (std::uint32_t i = 0; i < 40; ++i) {
        const float x = float(i);
        const float y = 1.0f + float(i % 2);  // two planes: not one flat emitter
        set.triangles.push_back({{x, y, 0}, {x + 1, y, 0}, {x, y, float(i % 3 + 1)}, kWhite, true, 1, i});
    }
    const LightSampler sampler(set);
    EXPECT_FALSE(sampler.selectsLocally());
    // Areas 1/2, 1, 3/2 in turn (14, 13 and 13 of them): the shares of power whatever the point.
    const double total = 14 * 0.5 + 13 * 1.0 + 13 * 1.5;
    EXPECT_NEAR(sampler.selectionProbability(0, {0, 0, 0}, {0, 1, 0}), 0.5 / total, 1e-6);
    EXPECT_NEAR(sampler.selectionProbability(2, {100, 0, 0}, {}), 1.5 / total, 1e-6);
    LightSamplerSettings allLocal;
    allLocal.maxLocalLights = 64;
    EXPECT_TRUE(LightSampler(set, allLocal).selectsLocally());
}

TEST(LightSampler, LocalSamplingIsDeterministic) {
    const LightSet set = mixedLights();
    const LightSampler a(set), b(set);
    UniformRng rng(82);
    for (int i = 0; i < 5000; ++i) {
        const Vec3f p{4.0f * rng.next() - 2.0f, rng.next() - 0.5f, 4.0f * rng.next() - 2.0f};
        const Vec3f n = normalize(Vec3f{rng.next() - 0.5f, rng.next() - 0.3f, rng.next() - 0.5f});
        const float u1 = rng.next();
        const Vec2f u2 = rng.next2();
        const std::optional<LightSample> sa = a.sample(p, n, {u1, u2.y}), sb = b.sample(p, n, {u1, u2.y});
        ASSERT_EQ(bool(sa), bool(sb));
        if (!sa) continue;
        ASSERT_EQ(sa->lightIndex, sb->lightIndex);
        ASSERT_EQ(std::memcmp(&sa->pdf, &sb->pdf, sizeof(float)), 0);
        ASSERT_EQ(sa->lightPoint, sb->lightPoint);
        ASSERT_EQ(sa->wi, sb->wi);
        ASSERT_EQ(sa->radiance, sb->radiance);
        // And repeatable on the same sampler.
        ASSERT_EQ(a.sample(p, n, {u1, u2.y})->lightPoint, sa->lightPoint);
    }
}

}  // namespace
}  // namespace versor
