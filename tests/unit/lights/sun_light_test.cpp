// A directional light with an angular diameter (a sun): its samples stay in its disc with the
// density pdf() claims, and the irradiance on a surface facing it is the one given, for the
// real sun's 0.53 degrees and for a wide disc. (The chi-square test of its directions is in
// tests/unit/sampling/light_chi_square_test.cpp.)
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "renderer/core/error.h"
#include "renderer/lights/directional_light.h"
#include "renderer/lights/light_sampler.h"
#include "tests/unit/lights/lights_test_support.h"

namespace versor {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

using lights_test::Estimate;
using lights_test::UniformRng;

// Irradiance on a surface with unit normal n from the sun, by Monte Carlo over its samples.
Estimate irradiance(const DirectionalLight& sun, const Vec3f& n, std::uint32_t seed) {
    UniformRng rng(seed);
    Estimate e;
    for (int i = 0; i < 200000; ++i) {
        const std::optional<LightSample> s = sun.sample({0, 0, 0}, rng.next2(), 1.0f);
        e.add(s ? double(s->radiance.x) * std::max(0.0f, dot(s->wi, n)) / s->pdf : 0.0);
    }
    return e;
}

TEST(SunLight, SurfaceFacingItReceivesTheGivenIrradiance) {
    const Vec3f direction = normalize(Vec3f{0.3f, -1.0f, 0.2f});
    for (const double diameter : {0.53, 20.0, 120.0}) {
        const DirectionalLight sun(direction, {2.0f, 2.0f, 2.0f}, float(diameter * kDegree));
        ASSERT_TRUE(sun.hasDisc());
        const Estimate facing = irradiance(sun, -direction, 11);
        EXPECT_NEAR(facing.mean(), 2.0, 4.0 * facing.standardError() + 1e-5) << diameter << " degrees";
    }
}

TEST(SunLight, SamplesLieInTheDiscWithTheDensityPdfClaims) {
    const Vec3f direction{0.0f, -1.0f, 0.0f};
    for (const double diameter : {0.53, 60.0}) {
        const double halfAngle = 0.5 * diameter * kDegree;
        const DirectionalLight sun(direction, {1.0f, 1.0f, 1.0f}, float(diameter * kDegree));
        const double solidAngle = 2.0 * std::numbers::pi * (1.0 - std::cos(halfAngle));
        UniformRng rng(23);
        double maxAngle = 0.0;
        for (int i = 0; i < 10000; ++i) {
            const std::optional<LightSample> s = sun.sample({1, 2, 3}, rng.next2(), 5.0f);
            ASSERT_TRUE(s);
            EXPECT_TRUE(s->isDelta) << "BSDF-sampled rays cannot hit it: the light sample takes weight 1";
            EXPECT_NEAR(s->pdf, 1.0 / solidAngle, 1e-5 / solidAngle);
            EXPECT_EQ(sun.pdf(s->wi), s->pdf);
            EXPECT_NEAR(length(s->wi), 1.0f, 1e-6f);
            maxAngle = std::max(maxAngle, std::acos(std::min(1.0, double(dot(s->wi, -direction)))));
        }
        // Float acos near 1 resolves angles of about 3e-4 rad, coarser than the sun.
        EXPECT_LE(maxAngle, halfAngle + 5e-4) << diameter << " degrees";
        EXPECT_GT(maxAngle, 0.9 * halfAngle) << "the samples fill the disc to its edge";
        EXPECT_EQ(sun.pdf(normalize(Vec3f{1.0f, -1.0f, 0.0f})), 0.0f) << "45 degrees off is outside";
    }
}

TEST(SunLight, ZeroDiameterIsParallelLight) {
    const DirectionalLight light({0, -1, 0}, {2, 2, 2}, 0.0f);
    EXPECT_FALSE(light.hasDisc());
    const std::optional<LightSample> s = light.sample({0, 0, 0}, {0.7f, 0.2f}, 1.0f);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->wi, (Vec3f{0, 1, 0}));
    EXPECT_EQ(s->pdf, 1.0f);
    EXPECT_EQ(s->radiance, (Rgb{2, 2, 2}));
    EXPECT_THROW(DirectionalLight({0, -1, 0}, {1, 1, 1}, -0.1f), Error);
    EXPECT_THROW(DirectionalLight({0, -1, 0}, {1, 1, 1}, 3.2f), Error);
}

TEST(SunLight, LocalSelectionKeepsItWhileAnyOfItsDiscIsAboveTheHorizon) {
    LightSet set;
    set.pointLights.push_back(PointLight({0.0f, 1.0f, 0.0f}, {1.0f, 1.0f, 1.0f}));
    // Sun 10 degrees across, straight overhead.
    set.directionalLights.push_back(DirectionalLight({0.0f, -1.0f, 0.0f}, {1.0f, 1.0f, 1.0f}, float(10 * kDegree)));
    const LightSampler sampler(set);
    ASSERT_TRUE(sampler.selectsLocally());
    // A wall whose normal is 93 degrees from the sun still sees the top 2 degrees of its disc;
    // at 97 degrees none of it.
    const auto normalAt = [](double degrees) {
        return Vec3f{float(std::sin(degrees * kDegree)), float(std::cos(degrees * kDegree)), 0.0f};
    };
    EXPECT_GT(sampler.selectionProbability(1, {0, 0, 0}, normalAt(93)), 0.0f);
    EXPECT_EQ(sampler.selectionProbability(1, {0, 0, 0}, normalAt(97)), 0.0f);
}

}  // namespace
}  // namespace versor
