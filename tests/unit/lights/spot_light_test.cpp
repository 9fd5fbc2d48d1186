// The spot light: its falloff at the axis, the inner and the outer cone, what a receiver gets,
// its power (the falloff integrated over the sphere), and local selection leaving it out where
// its cone does not reach.
#include "renderer/lights/spot_light.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "renderer/core/error.h"
#include "renderer/lights/light_sampler.h"

namespace versor {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

TEST(SpotLight, FalloffIsOneOnTheAxisAndInsideTheInnerConeAndZeroAtTheOuterCone) {
    const float cosInner = float(std::cos(20 * kDegree)), cosOuter = float(std::cos(30 * kDegree));
    EXPECT_EQ(spotFalloff(1.0f, cosInner, cosOuter), 1.0f);
    EXPECT_EQ(spotFalloff(cosInner, cosInner, cosOuter), 1.0f);
    EXPECT_EQ(spotFalloff(cosOuter, cosInner, cosOuter), 0.0f);
    EXPECT_EQ(spotFalloff(-1.0f, cosInner, cosOuter), 0.0f);
    // Halfway in cosine the ramp is 1/2, and KHR_lights_punctual's reference squares it.
    EXPECT_NEAR(spotFalloff(0.5f * (cosInner + cosOuter), cosInner, cosOuter), 0.25f, 1e-5f);
    // Equal cones: a hard edge, no division by zero.
    EXPECT_EQ(spotFalloff(cosOuter + 1e-6f, cosOuter, cosOuter), 1.0f);
    EXPECT_EQ(spotFalloff(cosOuter - 1e-6f, cosOuter, cosOuter), 0.0f);
}

TEST(SpotLight, ReceiverGetsIntensityTimesFalloffOverDistanceSquared) {
    const Vec3f position{0.0f, 4.0f, 0.0f};
    const Rgb intensity{10.0f, 20.0f, 5.0f};
    // Pointing straight down, inner 20 and outer 40 degrees.
    const SpotLight light(position, {0.0f, -3.0f, 0.0f}, intensity, float(20 * kDegree), float(40 * kDegree));
    EXPECT_EQ(light.direction(), (Vec3f{0.0f, -1.0f, 0.0f}));
    // On the axis: the full intensity.
    const std::optional<LightSample> onAxis = light.sample({0.0f, 0.0f, 0.0f});
    ASSERT_TRUE(onAxis);
    EXPECT_TRUE(onAxis->isDelta);
    EXPECT_EQ(onAxis->pdf, 1.0f);
    EXPECT_EQ(onAxis->lightPoint, position);
    EXPECT_NEAR(onAxis->radiance.y, 20.0f / 16.0f, 1e-6f);
    // 30 degrees off the axis, in the band: falloff ((cos 30 - cos 40) / (cos 20 - cos 40))^2.
    const double x = 4.0 * std::tan(30 * kDegree), d2 = 16.0 + x * x;
    const std::optional<LightSample> inBand = light.sample({float(x), 0.0f, 0.0f});
    ASSERT_TRUE(inBand);
    const double t =
        (std::cos(30 * kDegree) - std::cos(40 * kDegree)) / (std::cos(20 * kDegree) - std::cos(40 * kDegree));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(inBand->radiance[c], intensity[c] * t * t / d2, 1e-5 * intensity[c] / d2);
    // Outside the outer cone (50 degrees): nothing.
    EXPECT_FALSE(light.sample({float(4.0 * std::tan(50 * kDegree)), 0.0f, 0.0f}));
    // Behind the light: nothing.
    EXPECT_FALSE(light.sample({0.0f, 8.0f, 0.0f}));
}

// The falloff integrated over the sphere by the midpoint rule in cos theta (the falloff depends
// on it alone), independent of the closed form in power().
double integratedFalloff(float cosInner, float cosOuter) {
    const int steps = 1000000;
    double sum = 0.0;
    for (int i = 0; i < steps; ++i) {
        const double c = -1.0 + 2.0 * (i + 0.5) / steps;
        sum += spotFalloff(float(c), cosInner, cosOuter);
    }
    return 2.0 * std::numbers::pi * sum * 2.0 / steps;
}

TEST(SpotLight, PowerIsTheIntensityTimesTheFalloffIntegratedOverTheSphere) {
    const Rgb intensity{1.0f, 2.0f, 3.0f};
    for (const auto& [inner, outer] :
         {std::pair{0.0, 45.0}, std::pair{25.0, 30.0}, std::pair{60.0, 60.0}, std::pair{10.0, 90.0}}) {
        const SpotLight light({0, 0, 0}, {0, 0, 1}, intensity, float(inner * kDegree), float(outer * kDegree));
        const double expected = luminance(intensity) * integratedFalloff(light.cosInner(), light.cosOuter());
        EXPECT_NEAR(light.power(), expected, 1e-5 * expected) << inner << " / " << outer << " degrees";
    }
}

TEST(SpotLight, RejectsBadConesAndDirections) {
    EXPECT_THROW(SpotLight({0, 0, 0}, {0, 0, 0}, {1, 1, 1}, 0.1f, 0.2f), Error);
    EXPECT_THROW(SpotLight({0, 0, 0}, {0, 0, 1}, {1, 1, 1}, 0.3f, 0.2f), Error);
    EXPECT_THROW(SpotLight({0, 0, 0}, {0, 0, 1}, {1, 1, 1}, 0.0f, 0.0f), Error);
    EXPECT_THROW(SpotLight({0, 0, 0}, {0, 0, 1}, {1, 1, 1}, 0.1f, 1.6f), Error);
    EXPECT_THROW(SpotLight({0, 0, 0}, {0, 0, 1}, {1, -1, 1}, 0.1f, 0.2f), Error);
    EXPECT_THROW(SpotLight({std::nanf(""), 0, 0}, {0, 0, 1}, {1, 1, 1}, 0.1f, 0.2f), Error);
}

TEST(SpotLight, LocalSelectionNeverChoosesItWhereItsConeDoesNotReach) {
    LightSet set;
    set.pointLights.push_back(PointLight({3.0f, 2.0f, 0.0f}, {1.0f, 1.0f, 1.0f}));
    set.spotLights.push_back(SpotLight({0.0f, 2.0f, 0.0f}, {0.0f, -1.0f, 0.0f}, {5.0f, 5.0f, 5.0f}, float(10 * kDegree),
                                       float(20 * kDegree)));
    const LightSampler sampler(set);
    ASSERT_TRUE(sampler.selectsLocally());
    const Vec3f up{0.0f, 1.0f, 0.0f};
    // Under the spot it competes; 45 degrees off its axis it cannot light anything.
    EXPECT_GT(sampler.selectionProbability(1, {0.0f, 0.0f, 0.0f}, up), 0.5f);
    EXPECT_EQ(sampler.selectionProbability(1, {2.0f, 0.0f, 0.0f}, up), 0.0f);
    EXPECT_EQ(sampler.selectionProbability(0, {2.0f, 0.0f, 0.0f}, up), 1.0f);
}

}  // namespace
}  // namespace versor
