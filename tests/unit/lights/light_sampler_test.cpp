#include "renderer/lights/light_sampler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "renderer/core/error.h"
#include "renderer/math/frame.h"
#include "renderer/sampling/warp.h"
#include "tests/unit/lights/lights_test_support.h"

namespace versor {
namespace {

using lights_test::Estimate;
using lights_test::UniformRng;

constexpr double kPiD = std::numbers::pi;

// The strategies before per-point selection and solid-angle sampling: by power, by area.
const LightSamplerSettings kByPowerAndArea{0, std::numeric_limits<float>::infinity()};
// Both new strategies: local selection and solid-angle sampling.
const LightSamplerSettings kLocalAndSolidAngle{16, AreaLight::kDefaultMinSolidAngle};

// Six lights of every kind, all visible from the origin, with their expected powers.
struct MixedLights {
    LightSet set;
    std::vector<double> powers;
};

MixedLights mixedLights() {
    MixedLights m;
    const Rgb squareRadiance{3, 2, 1}, triangleRadiance{0.5f, 4, 0.5f};
    m.set.triangles = lights_test::squareEmitter(1.0f, 0.5f, squareRadiance, false);
    m.set.triangles.push_back({{-1, 0.5f, 2}, {1, 0.5f, 2}, {0, 0.5f, 3}, triangleRadiance, true, 8, 0});
    m.set.pointLights.push_back(PointLight({0, 2, 0}, {10, 10, 10}));
    m.set.directionalLights.push_back(DirectionalLight({0, -1, 0}, {2, 2, 2}));
    m.set.environment = EnvironmentLight(Rgb{0.1f, 0.1f, 0.1f});
    m.set.sceneRadius = 3.0f;
    const double r2 = 9.0;
    // pi A L per side for the triangles (areas 2, 2, 1), 4 pi I, pi r^2 E, pi r^2 * 4 pi L.
    m.powers = {kPiD * 2.0 * luminance(squareRadiance),
                kPiD * 2.0 * luminance(squareRadiance),
                2.0 * kPiD * 1.0 * luminance(triangleRadiance),
                4.0 * kPiD * 10.0,
                kPiD * r2 * 2.0,
                4.0 * kPiD * kPiD * r2 * double(luminance(Rgb{0.1f, 0.1f, 0.1f}))};
    return m;
}

TEST(LightSampler, SelectionIsProportionalToPowerWhenNotLocal) {
    const MixedLights m = mixedLights();
    const LightSampler sampler(m.set, kByPowerAndArea);
    ASSERT_FALSE(sampler.selectsLocally());
    ASSERT_EQ(sampler.lightCount(), 6u);
    ASSERT_EQ(sampler.areaLightCount(), 3u);
    double total = 0.0;
    for (double p : m.powers) total += p;
    std::vector<double> expected;
    for (std::size_t i = 0; i < 6; ++i) {
        expected.push_back(m.powers[i] / total);
        // Whatever the point and normal.
        EXPECT_NEAR(sampler.selectionProbability(i, {0, 0, 0}, {}), expected[i], 1e-6 * expected[i]) << "light " << i;
        EXPECT_EQ(sampler.selectionProbability(i, {5, -3, 1}, {0, -1, 0}),
                  sampler.selectionProbability(i, {0, 0, 0}, {}));
    }
    std::vector<std::uint64_t> counts(6);
    UniformRng rng(61);
    for (int i = 0; i < 200000; ++i) {
        const float u1 = rng.next();
        const std::optional<LightSample> s = sampler.sample({0, 0, 0}, {u1, rng.next()});
        ASSERT_TRUE(s);
        ASSERT_LT(s->lightIndex, 6u);
        ASSERT_EQ(s->isDelta, s->lightIndex == 3 || s->lightIndex == 4);
        ++counts[s->lightIndex];
    }
    const lights_test::ChiSquare c = lights_test::chiSquare(counts, expected);
    EXPECT_EQ(c.degreesOfFreedom, 5u);
    EXPECT_LT(c.statistic, lights_test::chiSquareCritical(c.degreesOfFreedom));
}

TEST(LightSampler, DeltaLightPdfIsTheSelectionProbability) {
    const LightSampler sampler(mixedLights().set);
    ASSERT_TRUE(sampler.selectsLocally());
    UniformRng rng(62);
    int deltas = 0;
    for (int i = 0; i < 20000; ++i) {
        const float u1 = rng.next();
        const std::optional<LightSample> s = sampler.sample({0, 0, 0}, {u1, rng.next()});
        ASSERT_TRUE(s);
        if (!s->isDelta) continue;
        ++deltas;
        ASSERT_EQ(s->pdf, sampler.selectionProbability(s->lightIndex, {0, 0, 0}, {}));
    }
    EXPECT_GT(deltas, 1000);
}

// A one-sided square emitter above a receiver under a constant sky that it partly hides.
// Irradiance = L_e * pi F + L_sky * pi (1 - F). Light samples and cosine-weighted ("BSDF")
// samples are combined by the power heuristic, which is unbiased only if the pdf lookups for
// BSDF-found directions agree with the densities sample() uses. receiverNormal is what the
// path tracer passes (the normal, or zero).
void expectUnbiasedMis(const LightSamplerSettings& settings, const Vec3f& receiverNormal, std::uint32_t seed) {
    const float emitted = 5.0f, sky = 1.0f;
    LightSet set;
    set.triangles = lights_test::squareEmitter(1.0f, 0.5f, {emitted, emitted, emitted}, false);
    set.environment = EnvironmentLight(Rgb{sky, sky, sky});
    set.sceneRadius = 2.0f;
    const LightSampler sampler(set, settings);
    const double piF = kPiD * 4.0 * lights_test::cornerRectangleFormFactor(1.0, 1.0, 0.5);
    const double expected = emitted * piF + sky * (kPiD - piF);

    const Vec3 origin{0, 0, 0};
    const Vec3f normal{0, 1, 0};
    // The nearest emitter triangle along a ray, or -1.
    const auto trace = [&](const Vec3f& w, double& distance) {
        int hit = -1;
        distance = std::numeric_limits<double>::infinity();
        for (int k = 0; k < 2; ++k) {
            const double t = lights_test::intersectTriangle(origin, Vec3(w), set.triangles[k]);
            if (t > 0.0 && t < distance) {
                distance = t;
                hit = k;
            }
        }
        return hit;
    };
    const auto powerHeuristic = [](double a, double b) { return a * a / (a * a + b * b); };

    Estimate e;
    UniformRng rng(seed);
    const Frame frame = Frame::fromNormal(normal);
    for (int i = 0; i < 200000; ++i) {
        double sum = 0.0;
        const float u1 = rng.next();
        if (const std::optional<LightSample> s = sampler.sample({0, 0, 0}, receiverNormal, {u1, rng.next()})) {
            const float cosine = dot(s->wi, normal);
            double distance;
            const bool isSky = s->lightIndex == 2;
            const bool visible = !isSky || trace(s->wi, distance) < 0;
            if (cosine > 0.0f && visible)
                sum += s->radiance.x * cosine / s->pdf * powerHeuristic(s->pdf, cosineHemispherePdf(cosine));
        }
        const Vec3f w = frame.toWorld(sampleCosineHemisphere(rng.next2()));
        const float cosine = dot(w, normal);
        const float pdfBsdf = cosineHemispherePdf(cosine);
        if (pdfBsdf > 0.0f) {
            double distance;
            const int k = trace(w, distance);
            float radiance, pdfLight;
            if (k >= 0) {
                const std::optional<std::uint32_t> light = sampler.findAreaLight(7, std::uint32_t(k));
                ASSERT_TRUE(light);
                radiance = sampler.areaLight(*light).emitted(-w).x;
                pdfLight = sampler.pdfAreaLight(*light, {0, 0, 0}, receiverNormal, w * float(distance));
            } else {
                radiance = sampler.environmentRadiance(w).x;
                pdfLight = sampler.pdfEnvironment({0, 0, 0}, receiverNormal, w);
            }
            sum += radiance * cosine / pdfBsdf * powerHeuristic(pdfBsdf, pdfLight);
        }
        e.add(sum);
    }
    EXPECT_LT(e.standardError(), 0.002 * expected);
    EXPECT_NEAR(e.mean(), expected, 5.0 * e.standardError());
}

TEST(LightSampler, MultipleImportanceSamplingWithBsdfSamplesIsUnbiased) { expectUnbiasedMis(kByPowerAndArea, {}, 63); }

TEST(LightSampler, MultipleImportanceSamplingIsUnbiasedWithLocalSelectionAndSolidAngleSampling) {
    expectUnbiasedMis(kLocalAndSolidAngle, {}, 65);
    expectUnbiasedMis(kLocalAndSolidAngle, {0, 1, 0}, 66);
    expectUnbiasedMis(LightSamplerSettings{}, {0, 1, 0}, 67);
}

TEST(LightSampler, UniformSelectionByPowerWhenAllPowersAreZero) {
    LightSet set;
    for (int i = 0; i < 3; ++i) set.pointLights.push_back(PointLight({float(i), 1, 0}, {0, 0, 0}));
    set.environment = EnvironmentLight(Rgb{0, 0, 0});
    const LightSampler byPower(set, kByPowerAndArea), local(set);
    ASSERT_EQ(byPower.lightCount(), 4u);
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_FLOAT_EQ(byPower.selectionProbability(i, {0, 0, 0}, {}), 0.25f);
        EXPECT_EQ(local.selectionProbability(i, {0, 0, 0}, {}), 0.0f);  // no light can contribute
    }
    UniformRng rng(64);
    for (int i = 0; i < 1000; ++i) {
        const float u1 = rng.next();
        const Vec2f u2 = rng.next2();
        ASSERT_FALSE(byPower.sample({0, 0, 0}, {u1, u2.y}));  // black lights carry nothing
        ASSERT_FALSE(local.sample({0, 0, 0}, {u1, u2.y}));
    }
}

TEST(LightSampler, EmptySceneSamplesNothing) {
    const LightSampler sampler(LightSet{});
    EXPECT_EQ(sampler.lightCount(), 0u);
    EXPECT_FALSE(sampler.sample({0, 0, 0}, {0.5f, 0.5f}));
    EXPECT_EQ(sampler.environment(), nullptr);
    EXPECT_EQ(sampler.environmentRadiance({0, 1, 0}), Rgb{});
    EXPECT_EQ(sampler.pdfEnvironment({0, 0, 0}, {}, {0, 1, 0}), 0.0f);
    EXPECT_FALSE(sampler.findAreaLight(0, 0));
    EXPECT_EQ(sampler.selectionProbability(0, {0, 0, 0}, {}), 0.0f);
}

TEST(LightSampler, FindsAreaLightsByInstanceAndPrimitiveId) {
    const Rgb white{1, 1, 1};
    LightSet set;
    const auto tri = [&](std::uint32_t instance, std::uint32_t primitive, const Rgb& l) {
        const float x = float(set.triangles.size()) * 2.0f;
        set.triangles.push_back({{x, 0, 0}, {x + 1, 0, 0}, {x, 0, 1}, l, false, instance, primitive});
    };
    tri(2, 5, white);
    tri(2, 6, Rgb{});  // black: not a light
    tri(1, 5, white);
    tri(0xffffffffu, 0xffffffffu, white);
    tri(2, 9, white);
    const LightSampler sampler(set);
    ASSERT_EQ(sampler.areaLightCount(), 4u);
    for (const auto& [instance, primitive] : {std::pair{2u, 5u}, {1u, 5u}, {0xffffffffu, 0xffffffffu}, {2u, 9u}}) {
        const std::optional<std::uint32_t> index = sampler.findAreaLight(instance, primitive);
        ASSERT_TRUE(index) << instance << "/" << primitive;
        EXPECT_EQ(sampler.areaLight(*index).triangle().instanceId, instance);
        EXPECT_EQ(sampler.areaLight(*index).triangle().primitiveId, primitive);
    }
    EXPECT_FALSE(sampler.findAreaLight(2, 6));
    EXPECT_FALSE(sampler.findAreaLight(5, 2));
    EXPECT_FALSE(sampler.findAreaLight(3, 3));
}

TEST(LightSampler, RejectsDuplicateTrianglesAndBadSceneRadius) {
    LightSet set;
    set.triangles = lights_test::squareEmitter(1.0f, 1.0f, {1, 1, 1}, false);
    set.triangles[1].primitiveId = 0;
    try {
        LightSampler sampler(set);
        FAIL() << "a duplicate triangle was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("(instance 7, primitive 0) is given twice"), std::string::npos)
            << e.what();
    }
    for (float r : {-1.0f, std::numeric_limits<float>::infinity(), std::nanf("")}) {
        LightSet bad;
        bad.sceneRadius = r;
        EXPECT_THROW(LightSampler sampler(bad), Error) << r;
    }
}

}  // namespace
}  // namespace versor
