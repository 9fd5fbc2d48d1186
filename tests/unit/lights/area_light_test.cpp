#include "renderer/lights/area_light.h"

#include <gtest/gtest.h>

#include <limits>
#include <numbers>
#include <vector>

#include "renderer/core/error.h"
#include "renderer/lights/light_sampler.h"
#include "tests/unit/lights/lights_test_support.h"

namespace versor {
namespace {

using lights_test::Estimate;
using lights_test::UniformRng;

constexpr float kHalfSize = 1.0f, kHeight = 0.5f;
const Rgb kRadiance{3.0f, 2.0f, 1.0f};

LightSampler squareSampler(bool twoSided, const LightSamplerSettings& settings = {}) {
    LightSet set;
    set.triangles = lights_test::squareEmitter(kHalfSize, kHeight, kRadiance, twoSided);
    set.sceneRadius = 2.0f;
    return LightSampler(set, settings);
}

// The strategies before per-point selection and solid-angle sampling: by power, by area.
const LightSamplerSettings kByPowerAndArea{0, std::numeric_limits<float>::infinity()};
const LightSamplerSettings kSolidAngle{16, AreaLight::kDefaultMinSolidAngle};

// Irradiance / radiance at a point on the square's axis, distance kHeight from it, facing it.
double analyticIrradianceOverRadiance() {
    return std::numbers::pi * 4.0 * lights_test::cornerRectangleFormFactor(kHalfSize, kHalfSize, kHeight);
}

// Monte Carlo irradiance (red channel) at `point` with unit `normal`, by light sampling.
Estimate estimateIrradiance(const LightSampler& sampler, const Vec3f& point, const Vec3f& normal, int n,
                            std::uint32_t seed) {
    Estimate e;
    UniformRng rng(seed);
    for (int i = 0; i < n; ++i) {
        const float u1 = rng.next();
        const std::optional<LightSample> s = sampler.sample(point, {u1, rng.next()});
        e.add(s ? double(s->radiance.x) * std::max(0.0f, dot(s->wi, normal)) / double(s->pdf) : 0.0);
    }
    return e;
}

TEST(AreaLight, ReferenceFormulasAgree) {
    // The two analytic references used below, against each other: the square seen from its
    // axis as four corner rectangles, and Lambert's polygon formula.
    const std::vector<Vec3> square = {{-1, 0.5, -1}, {1, 0.5, -1}, {1, 0.5, 1}, {-1, 0.5, 1}};
    EXPECT_NEAR(analyticIrradianceOverRadiance(),
                lights_test::polygonIrradianceOverRadiance(square, {0, 0, 0}, {0, 1, 0}), 1e-12);
    // An infinite plane gives pi L.
    EXPECT_NEAR(4.0 * lights_test::cornerRectangleFormFactor(1e9, 1e9, 1.0), 1.0, 1e-8);
}

TEST(AreaLight, IrradianceBelowSquareEmitterMatchesFormFactor) {
    const double expected = double(kRadiance.x) * analyticIrradianceOverRadiance();
    std::uint32_t seed = 31;
    for (const LightSamplerSettings& settings : {kByPowerAndArea, kSolidAngle}) {
        const Estimate e = estimateIrradiance(squareSampler(false, settings), {0, 0, 0}, {0, 1, 0}, 1 << 20, seed++);
        // Five standard errors: a correct sampler fails with probability ~6e-7. The standard
        // error itself must be small (0.15%, so the tolerance is under 0.75%), or the test
        // would not notice a bias of a percent.
        EXPECT_LT(e.standardError(), 0.0015 * expected);
        EXPECT_NEAR(e.mean(), expected, 5.0 * e.standardError());
    }
}

TEST(AreaLight, OneSidedLightSendsNothingBackwards) {
    const LightSampler sampler = squareSampler(false);
    UniformRng rng(32);
    for (int i = 0; i < 10000; ++i) {
        const float u1 = rng.next();
        ASSERT_FALSE(sampler.sample({0.2f, 2.0f * kHeight, -0.3f}, {u1, rng.next()}));
    }
    const AreaLight& light = sampler.areaLight(0);
    EXPECT_EQ(light.emitted({0, -1, 0}), kRadiance);
    EXPECT_EQ(light.emitted({0, 1, 0}), Rgb{});
    EXPECT_EQ(light.emitted(normalize(Vec3f{1, 1, 0})), Rgb{});
}

TEST(AreaLight, TwoSidedLightLightsBothSides) {
    const LightSampler sampler = squareSampler(true);
    const double expected = double(kRadiance.x) * analyticIrradianceOverRadiance();
    // Mirror images of each other through the emitter's plane: the same irradiance.
    for (const auto& [point, normal] :
         {std::pair{Vec3f{0, 0, 0}, Vec3f{0, 1, 0}}, std::pair{Vec3f{0, 2.0f * kHeight, 0}, Vec3f{0, -1, 0}}}) {
        const Estimate e = estimateIrradiance(sampler, point, normal, 1 << 20, 33);
        EXPECT_LT(e.standardError(), 0.0015 * expected);
        EXPECT_NEAR(e.mean(), expected, 5.0 * e.standardError());
        const Estimate solidAngle = estimateIrradiance(squareSampler(true, kSolidAngle), point, normal, 1 << 18, 34);
        EXPECT_LT(solidAngle.standardError(), 0.0015 * expected);
        EXPECT_NEAR(solidAngle.mean(), expected, 5.0 * solidAngle.standardError());
    }
    EXPECT_EQ(sampler.areaLight(0).emitted({0, 1, 0}), kRadiance);
    EXPECT_EQ(sampler.areaLight(0).emitted({0, -1, 0}), kRadiance);
}

TEST(AreaLight, AreaSamplePdfEqualsPdfLookupForTheSameDirection) {
    const LightSampler sampler = squareSampler(false, kByPowerAndArea);
    UniformRng rng(34);
    int checked = 0;
    for (int i = 0; i < 20000; ++i) {
        const Vec3f ref{4.0f * rng.next() - 2.0f, -rng.next(), 4.0f * rng.next() - 2.0f};
        const float u1 = rng.next();
        const std::optional<LightSample> s = sampler.sample(ref, {u1, rng.next()});
        ASSERT_TRUE(s);
        const std::uint32_t index = s->lightIndex;
        ASSERT_EQ(sampler.findAreaLight(7, sampler.areaLight(index).triangle().primitiveId), index);
        // The lookup the path tracer makes for the sampled point: bit-identical.
        ASSERT_EQ(sampler.pdfAreaLight(index, ref, s->lightPoint), s->pdf);
        // The lookup it makes after tracing wi and hitting the light itself: the hit point
        // differs from the sample by rounding only.
        const double t = (double(kHeight) - ref.y) / s->wi.y;
        const Vec3f hit = ref + s->wi * float(t);
        EXPECT_NEAR(sampler.pdfAreaLight(index, ref, hit) / s->pdf, 1.0f, 1e-4f);
        // And the density from first principles: selection 1/2 times d^2 / (area |cos|).
        const Vec3 d = Vec3(s->lightPoint) - Vec3(ref);
        const double expected = 0.5 * dot(d, d) / (2.0 * std::abs(d.y) / length(d));
        EXPECT_NEAR(s->pdf / expected, 1.0, 1e-5);
        EXPECT_NEAR(s->distance, length(d), 1e-5 * length(d));
        EXPECT_FALSE(s->isDelta);
        ++checked;
    }
    EXPECT_EQ(checked, 20000);
}

TEST(AreaLight, PowerIsPiTimesAreaTimesLuminanceAndTwiceThatTwoSided) {
    const std::vector<EmissiveTriangle> t = lights_test::squareEmitter(kHalfSize, kHeight, kRadiance, false);
    const AreaLight oneSided(t[0]);
    EXPECT_FLOAT_EQ(oneSided.area(), 2.0f);
    EXPECT_EQ(oneSided.normal(), (Vec3f{0, -1, 0}));
    EXPECT_NEAR(oneSided.power(), std::numbers::pi * 2.0 * luminance(kRadiance), 1e-12);
    EmissiveTriangle both = t[0];
    both.twoSided = true;
    EXPECT_NEAR(AreaLight(both).power(), 2.0 * oneSided.power(), 1e-12);
}

TEST(AreaLight, RejectsNonFiniteVerticesAndBadRadiance) {
    EmissiveTriangle t = lights_test::squareEmitter(1.0f, 1.0f, kRadiance, false)[0];
    t.instanceId = 3;
    t.primitiveId = 17;
    EmissiveTriangle negative = t;
    negative.radiance = {1.0f, -1.0f, 0.0f};
    try {
        AreaLight light(negative);
        FAIL() << "negative radiance was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("instance 3, primitive 17"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("radiance (1, -1, 0)"), std::string::npos) << e.what();
    }
    EmissiveTriangle nanVertex = t;
    nanVertex.p1.y = std::nanf("");
    EXPECT_THROW(AreaLight light(nanVertex), Error);
    EmissiveTriangle infRadiance = t;
    infRadiance.radiance.z = std::numeric_limits<float>::infinity();
    EXPECT_THROW(AreaLight light(infRadiance), Error);
}

TEST(AreaLight, DegenerateOrBlackTrianglesAreNotLights) {
    LightSet set;
    set.triangles = lights_test::squareEmitter(1.0f, 1.0f, Rgb{}, false);                // black
    set.triangles.push_back({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, kRadiance, false, 9, 4});  // collinear
    const LightSampler sampler(set);
    EXPECT_EQ(sampler.lightCount(), 0u);
    EXPECT_FALSE(sampler.findAreaLight(7, 0));
    EXPECT_FALSE(sampler.findAreaLight(9, 4));
    EXPECT_FALSE(sampler.sample({0, 0, 0}, {0.5f, 0.5f}));
    // Sampling a zero-area triangle directly yields nothing rather than an infinite pdf.
    const AreaLight degenerate(set.triangles[2]);
    EXPECT_EQ(degenerate.area(), 0.0f);
    EXPECT_FALSE(degenerate.sample({0, 5, 0}, {0.3f, 0.6f}));
    EXPECT_EQ(degenerate.pdf({0, 5, 0}, {1, 1, 1}), 0.0f);
}

}  // namespace
}  // namespace versor
