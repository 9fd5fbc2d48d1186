#include "renderer/lights/point_light.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "renderer/core/error.h"
#include "renderer/lights/directional_light.h"
#include "renderer/lights/light_sampler.h"

namespace versor {
namespace {

TEST(PointLight, IrradianceIsIntensityTimesCosineOverDistanceSquared) {
    const Vec3f position{1.0f, 3.0f, -2.0f};
    const Rgb intensity{10.0f, 20.0f, 5.0f};
    LightSet set;
    set.pointLights.push_back(PointLight(position, intensity));
    const LightSampler sampler(set);
    const Vec3f ref{0.5f, -1.0f, 0.25f};
    const Vec3f normal = normalize(Vec3f{0.2f, 1.0f, 0.1f});
    const std::optional<LightSample> s = sampler.sample(ref, {0.7f, 0.9f});
    ASSERT_TRUE(s);
    EXPECT_TRUE(s->isDelta);
    EXPECT_EQ(s->pdf, 1.0f);
    EXPECT_EQ(s->lightPoint, position);
    // Reference in double: E = I cos(theta) / d^2.
    const Vec3 d = Vec3(position) - Vec3(ref);
    const double distance = length(d), cosTheta = dot(Vec3(normal), d) / distance;
    EXPECT_NEAR(s->distance, distance, 1e-6 * distance);
    EXPECT_NEAR(length(s->wi), 1.0f, 1e-6f);
    for (int c = 0; c < 3; ++c) {
        const double irradiance = s->radiance[c] * dot(s->wi, normal) / s->pdf;
        const double expected = intensity[c] * cosTheta / (distance * distance);
        EXPECT_NEAR(irradiance, expected, 1e-6 * expected) << "channel " << c;
    }
}

TEST(PointLight, PowerIsFourPiTimesLuminanceOfIntensity) {
    const PointLight light({0, 0, 0}, {1.0f, 2.0f, 3.0f});
    EXPECT_NEAR(light.power(), 4.0 * std::numbers::pi * luminance(Rgb{1.0f, 2.0f, 3.0f}), 1e-12);
}

TEST(PointLight, AtTheReferencePointOrBlackGivesNoSample) {
    EXPECT_FALSE(PointLight({1, 2, 3}, {1, 1, 1}).sample({1, 2, 3}));
    EXPECT_FALSE(PointLight({1, 2, 3}, {0, 0, 0}).sample({0, 0, 0}));
}

TEST(PointLight, RejectsNonFinitePositionAndBadIntensity) {
    EXPECT_THROW(PointLight({0, std::nanf(""), 0}, {1, 1, 1}), Error);
    EXPECT_THROW(PointLight({0, 0, 0}, {1, -1, 1}), Error);
    EXPECT_THROW(PointLight({0, 0, 0}, {1, std::numeric_limits<float>::infinity(), 1}), Error);
}

TEST(DirectionalLight, ArrivesAgainstItsDirectionWithItsIrradiance) {
    const Rgb irradiance{2.0f, 1.0f, 0.5f};
    // A sun low in the -x sky shining toward +x and down: travel direction (2, -2, 0).
    const DirectionalLight light({2.0f, -2.0f, 0.0f}, irradiance);
    const float r = std::sqrt(0.5f);
    EXPECT_NEAR(light.direction().x, r, 1e-7f);
    EXPECT_NEAR(light.direction().y, -r, 1e-7f);
    const Vec3f ref{0.5f, 0.0f, -1.0f};
    const std::optional<LightSample> s = light.sample(ref, {0.3f, 0.6f}, 10.0f);
    ASSERT_TRUE(s);
    EXPECT_TRUE(s->isDelta);
    EXPECT_EQ(s->pdf, 1.0f);
    EXPECT_EQ(s->wi, -light.direction());
    EXPECT_EQ(s->radiance, irradiance);
    EXPECT_TRUE(std::isinf(s->distance));
    // The shadow-ray target lies 2 r along wi: outside the bounding sphere for any point in it.
    EXPECT_NEAR(length(s->lightPoint - ref), 20.0f, 1e-4f);
    EXPECT_NEAR(dot(normalize(s->lightPoint - ref), s->wi), 1.0f, 1e-6f);
    // A floor (normal +y) receives E cos 45 degrees.
    EXPECT_NEAR(s->radiance.x * dot(s->wi, Vec3f{0, 1, 0}) / s->pdf, 2.0f * r, 1e-6f);
    EXPECT_NEAR(light.power(10.0), std::numbers::pi * 100.0 * luminance(irradiance), 1e-9);
}

TEST(DirectionalLight, RejectsZeroOrNonFiniteDirectionAndBadIrradiance) {
    EXPECT_THROW(DirectionalLight({0, 0, 0}, {1, 1, 1}), Error);
    EXPECT_THROW(DirectionalLight({0, std::numeric_limits<float>::infinity(), 0}, {1, 1, 1}), Error);
    EXPECT_THROW(DirectionalLight({0, -1, 0}, {std::nanf(""), 1, 1}), Error);
}

}  // namespace
}  // namespace versor
