// Sphere and disk lights: their power, what a receiver gets from them (the irradiance of a
// Lambertian sphere or disc in closed form, as Monte Carlo means of their samples), the dark
// inside of a sphere, ray intersection, pdfs that match the samples to the bit through the
// LightSampler (selection included), and their light bounds.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "renderer/core/error.h"
#include "renderer/lights/disk_light.h"
#include "renderer/lights/light_bounds.h"
#include "renderer/lights/light_sampler.h"
#include "renderer/lights/sphere_light.h"
#include "tests/unit/lights/lights_test_support.h"

namespace versor {
namespace {

using lights_test::UniformRng;

constexpr double kPi = std::numbers::pi;

// The Monte Carlo irradiance sum L cos / pdf of `samples` light samples at p (normal n), with
// its standard error.
template <typename Light>
std::pair<double, double> irradiance(const Light& light, const Vec3f& p, const Vec3f& n, int samples,
                                     std::uint32_t seed) {
    UniformRng rng(seed);
    double sum = 0.0, sumSquares = 0.0;
    for (int i = 0; i < samples; ++i) {
        const std::optional<LightSample> s = light.sample(p, rng.next2());
        if (!s) continue;
        const double e = s->radiance.x * std::max(0.0f, dot(s->wi, n)) / s->pdf;
        sum += e;
        sumSquares += e * e;
    }
    const double mean = sum / samples;
    return {mean, std::sqrt((sumSquares / samples - mean * mean) / samples)};
}

TEST(SphereLight, PowerIsPiTimesAreaTimesRadiance) {
    const SphereLight light({1, 2, 3}, 0.5f, {2.0f, 2.0f, 2.0f});
    EXPECT_NEAR(light.power(), kPi * 4.0 * kPi * 0.25 * 2.0, 1e-9);
}

TEST(SphereLight, ReceiverGetsThePointLightIrradianceOfItsProjectedDisc) {
    // A sphere wholly above a receiver's horizon gives exactly what a point of intensity
    // pi r^2 L at its centre gives: E = pi r^2 L cos / d^2.
    const SphereLight light({0.3f, 1.5f, -0.2f}, 0.6f, {3.0f, 3.0f, 3.0f});
    const Vec3f n{0.0f, 1.0f, 0.0f};
    std::uint32_t seed = 1;
    for (const Vec3f p : {Vec3f{0, 0, 0}, Vec3f{1.5f, 0.2f, 0.4f}, Vec3f{0.3f, 0.8f, -0.2f}}) {
        const Vec3 d = Vec3(light.center()) - Vec3(p);
        const double expected = kPi * 0.36 * 3.0 * (d.y / length(d)) / dot(d, d);
        const auto [mean, error] = irradiance(light, p, n, 20000, seed++);
        EXPECT_NEAR(mean, expected, 5.0 * error + 1e-6 * expected) << p.x << ", " << p.y << ", " << p.z;
        EXPECT_LT(error, 0.02 * expected) << "cone sampling of a wholly visible sphere has little noise";
    }
}

TEST(SphereLight, InsideIsDarkByEveryStrategy) {
    const SphereLight light({0, 0, 0}, 1.0f, {1, 1, 1});
    const Vec3f inside{0.2f, -0.5f, 0.3f};
    EXPECT_FALSE(light.sample(inside, {0.3f, 0.7f}));
    EXPECT_FALSE(light.sample({1.0f, 0.0f, 0.0f}, {0.3f, 0.7f})) << "on the surface";
    EXPECT_EQ(light.pdf(inside), 0.0f);
    EXPECT_FALSE(light.intersect(inside, {1, 0, 0}, 10.0f));
    EXPECT_EQ(LightBounds::sphere(light).importance(inside, {0, 1, 0}), 0.0f);
    EXPECT_EQ(LightBounds::sphere(light).importance(inside, {0, 0, 0}), 0.0f);
}

TEST(SphereLight, RaysEnterItAtTheNearSurface) {
    const SphereLight light({0, 0, -5}, 1.0f, {1, 1, 1});
    const std::optional<float> t = light.intersect({0, 0, 0}, {0, 0, -2}, 100.0f);
    ASSERT_TRUE(t);
    EXPECT_NEAR(*t, 2.0f, 1e-6f) << "in units of the direction's length: 4 m at 2 m per unit";
    EXPECT_FALSE(light.intersect({0, 0, 0}, {0, 0, -1}, 3.9f)) << "the scene's hit comes first";
    EXPECT_FALSE(light.intersect({0, 0, 0}, {0, 0, 1}, 100.0f)) << "behind the ray";
    EXPECT_FALSE(light.intersect({0, 0, 0}, normalize(Vec3f{0.21f, 0, -1}), 100.0f)) << "passes beside it";
    EXPECT_TRUE(light.intersect({0, 0, 0}, normalize(Vec3f{0.19f, 0, -1}), 100.0f));
}

TEST(SphereLight, SampledPointsLieOnTheVisibleCap) {
    const SphereLight light({0, 2, 0}, 0.5f, {1, 1, 1});
    UniformRng rng(7);
    for (int i = 0; i < 1000; ++i) {
        const std::optional<LightSample> s = light.sample({0.1f, 0, 0.2f}, rng.next2());
        ASSERT_TRUE(s);
        EXPECT_NEAR(length(s->lightPoint - light.center()), 0.5f, 1e-5f);
        EXPECT_GT(dot(s->lightNormal, -s->wi), -1e-4f) << "the normal faces the receiver";
        EXPECT_EQ(s->pdf, light.pdf({0.1f, 0, 0.2f}));
    }
}

TEST(SphereLight, RejectsBadValues) {
    EXPECT_THROW(SphereLight({0, 0, 0}, 0.0f, {1, 1, 1}), Error);
    EXPECT_THROW(SphereLight({0, 0, 0}, std::numeric_limits<float>::infinity(), {1, 1, 1}), Error);
    EXPECT_THROW(SphereLight({std::nanf(""), 0, 0}, 1.0f, {1, 1, 1}), Error);
    EXPECT_THROW(SphereLight({0, 0, 0}, 1.0f, {1, -1, 1}), Error);
}

TEST(DiskLight, PowerIsPiTimesAreaTimesRadianceTwiceIfTwoSided) {
    EXPECT_NEAR(DiskLight({0, 0, 0}, {0, -1, 0}, 0.5f, {2, 2, 2}).power(), kPi * kPi * 0.25 * 2.0, 1e-6);
    EXPECT_NEAR(DiskLight({0, 0, 0}, {0, -1, 0}, 0.5f, {2, 2, 2}, true).power(), 2.0 * kPi * kPi * 0.25 * 2.0, 1e-6);
}

TEST(DiskLight, ReceiverOnItsAxisGetsTheDiscsIrradiance) {
    // A disc of radius R at height h facing a parallel receiver on its axis: E = pi L R^2 / (h^2 + R^2).
    const DiskLight light({0.5f, 2.0f, 0.0f}, {0, -3, 0}, 1.5f, {2, 2, 2});
    const auto [mean, error] = irradiance(light, {0.5f, 0.0f, 0.0f}, {0, 1, 0}, 40000, 11);
    const double expected = kPi * 2.0 * 2.25 / (4.0 + 2.25);
    EXPECT_NEAR(mean, expected, 5.0 * error);
    // Behind it nothing, unless two-sided.
    EXPECT_FALSE(light.sample({0.5f, 3.0f, 0.0f}, {0.3f, 0.6f}));
    const DiskLight twoSided({0.5f, 2.0f, 0.0f}, {0, -3, 0}, 1.5f, {2, 2, 2}, true);
    EXPECT_NEAR(irradiance(twoSided, {0.5f, 4.0f, 0.0f}, {0, -1, 0}, 40000, 12).first, expected, 0.03 * expected);
}

TEST(DiskLight, RaysCrossItOnAnEmittingFace) {
    const DiskLight light({0, 2, 0}, {0, -1, 0}, 1.0f, {1, 1, 1});
    const std::optional<Vec3f> hit = light.intersect({0.5f, 0, 0.2f}, {0, 1, 0}, 10.0f);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->y, 2.0f, 1e-6f);
    EXPECT_NEAR(hit->x, 0.5f, 1e-6f);
    EXPECT_FALSE(light.intersect({0.5f, 4, 0.2f}, {0, -1, 0}, 10.0f)) << "its back";
    EXPECT_FALSE(light.intersect({1.5f, 0, 0}, {0, 1, 0}, 10.0f)) << "outside the radius";
    EXPECT_FALSE(light.intersect({0, 0, 0}, {0, 1, 0}, 1.5f)) << "the scene's hit comes first";
    EXPECT_FALSE(light.intersect({0, 0, 0}, {1, 0, 0}, 10.0f)) << "parallel";
    const DiskLight twoSided({0, 2, 0}, {0, -1, 0}, 1.0f, {1, 1, 1}, true);
    EXPECT_TRUE(twoSided.intersect({0.5f, 4, 0.2f}, {0, -1, 0}, 10.0f));
}

TEST(DiskLight, RejectsBadValues) {
    EXPECT_THROW(DiskLight({0, 0, 0}, {0, 0, 0}, 1.0f, {1, 1, 1}), Error);
    EXPECT_THROW(DiskLight({0, 0, 0}, {0, 1, 0}, -1.0f, {1, 1, 1}), Error);
    EXPECT_THROW(DiskLight({0, 0, 0}, {0, 1, 0}, 1.0f, {1, std::nanf(""), 1}), Error);
}

// Two shape lights and a point light: few enough for local selection, so the pdfs carry a
// probability that depends on the shading point.
LightSet shapeLightSet() {
    LightSet set;
    set.pointLights.push_back(PointLight({3, 1, 0}, {2, 2, 2}));
    set.sphereLights.push_back(SphereLight({0, 2, 0}, 0.4f, {5, 5, 5}));
    set.diskLights.push_back(DiskLight({-1, 1.5f, 0.5f}, {0.3f, -1, 0}, 0.7f, {3, 3, 3}));
    set.sceneRadius = 5.0f;
    return set;
}

TEST(ShapeLights, PdfsOfBsdfFoundDirectionsMatchTheSamplesToTheBit) {
    const LightSampler sampler(shapeLightSet());
    ASSERT_TRUE(sampler.selectsLocally());
    ASSERT_TRUE(sampler.hasShapeLights());
    const Vec3f p{0.2f, 0.0f, 0.1f}, n{0, 1, 0};
    UniformRng rng(21);
    int found[2] = {0, 0};
    for (int i = 0; i < 2000; ++i) {
        const std::optional<LightSample> s = sampler.sample(p, n, rng.next2());
        if (!s || s->isDelta) continue;
        // The ray towards the sample finds that light, with the sample's density.
        int crossings = 0;
        sampler.forEachShapeLightCrossing(p, s->wi, std::numeric_limits<float>::infinity(), false, p, n,
                                          [&](const LightSampler::ShapeLightCrossing& c) {
                                              ++crossings;
                                              // A sphere's density is the same over its cone; a
                                              // disc's depends on the point, which the ray
                                              // finds again only to rounding.
                                              if (s->lightIndex == 1)
                                                  EXPECT_EQ(c.pdf, s->pdf);
                                              else
                                                  EXPECT_NEAR(c.pdf, s->pdf, 1e-5f * s->pdf);
                                              EXPECT_EQ(c.radiance.x, s->radiance.x);
                                          });
        EXPECT_EQ(crossings, 1);
        ASSERT_TRUE(s->lightIndex == 1 || s->lightIndex == 2);
        ++found[s->lightIndex - 1];
        if (s->lightIndex == 1)
            EXPECT_EQ(sampler.pdfSphereLight(0, p, n), s->pdf);
        else
            EXPECT_EQ(sampler.pdfDiskLight(0, p, n, s->lightPoint), s->pdf);
    }
    EXPECT_GT(found[0], 100);
    EXPECT_GT(found[1], 100);
}

TEST(ShapeLights, CameraRaysSkipLightsHiddenFromTheCamera) {
    LightSet set;
    set.sphereLights.push_back(SphereLight({0, 0, -3}, 0.5f, {1, 1, 1}, false));
    set.diskLights.push_back(DiskLight({0, 0, -5}, {0, 0, 1}, 0.5f, {2, 2, 2}));
    const LightSampler sampler(set);
    const auto count = [&](bool cameraRay) {
        int crossings = 0;
        sampler.forEachShapeLightCrossing({0, 0, 0}, {0, 0, -1}, 100.0f, cameraRay, {0, 0, 0}, {},
                                          [&](const LightSampler::ShapeLightCrossing&) { ++crossings; });
        return crossings;
    };
    EXPECT_EQ(count(true), 1) << "the disc behind the hidden sphere still shows";
    EXPECT_EQ(count(false), 2) << "a reflected ray sees both";
}

TEST(ShapeLights, SelectionByPowerCountsTheirFlux) {
    LightSet set = shapeLightSet();
    const LightSampler byPower(set, LightSamplerSettings{0});
    ASSERT_FALSE(byPower.selectsLocally());
    const double powers[3] = {set.pointLights[0].power(), set.sphereLights[0].power(), set.diskLights[0].power()};
    const double total = powers[0] + powers[1] + powers[2];
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(byPower.selectionProbability(i, {}, {}), powers[i] / total, 1e-6) << "light " << i;
}

TEST(ShapeLights, BoundsAreZeroExactlyWhereTheLightIsOutOfReach) {
    const SphereLight sphere({0, 2, 0}, 0.5f, {1, 1, 1});
    const LightBounds sb = LightBounds::sphere(sphere);
    EXPECT_EQ(sb.importance({0, 0, 0}, {0, -1, 0}), 0.0f) << "wholly below the horizon";
    EXPECT_GT(sb.importance({0, 1.8f, 3}, {0, -1, 0}), 0.0f) << "its lower part above the horizon";
    EXPECT_NEAR(sb.importance({0, 0, 0}, {0, 1, 0}), kPi * 0.25 * luminance(Rgb{1, 1, 1}) / 4.0, 1e-6)
        << "on its axis: the irradiance itself";
    const DiskLight disk({0, 2, 0}, {0, -1, 0}, 0.5f, {1, 1, 1});
    const LightBounds db = LightBounds::disk(disk);
    EXPECT_EQ(db.importance({0, 3, 0}, {0, 0, 0}), 0.0f) << "behind a one-sided disc";
    EXPECT_EQ(db.importance({3, 1, 0}, {1, 0, 0}), 0.0f) << "wholly below the horizon";
    EXPECT_GT(db.importance({0.4f, 1, 0}, {1, 0, 0}), 0.0f) << "part of it above the horizon";
    EXPECT_GT(db.importance({0, 0, 0}, {0, 1, 0}), 0.0f);
}

}  // namespace
}  // namespace versor
