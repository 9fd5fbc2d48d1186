#include "renderer/lights/environment_light.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <numbers>
#include <vector>

#include "renderer/core/error.h"
#include "renderer/lights/light_sampler.h"
#include "renderer/sampling/warp.h"
#include "tests/unit/lights/lights_test_support.h"

namespace versor {
namespace {

using lights_test::Estimate;
using lights_test::UniformRng;

std::shared_ptr<const EnvironmentMap> makeMap(std::size_t w, std::size_t h,
                                              const std::function<Rgb(std::size_t, std::size_t)>& pixel) {
    std::vector<Rgb> pixels;
    for (std::size_t y = 0; y < h; ++y)
        for (std::size_t x = 0; x < w; ++x) pixels.push_back(pixel(x, y));
    return std::make_shared<const EnvironmentMap>(w, h, std::move(pixels));
}

// Rotation by `angle` about unit `axis` (Rodrigues), as worldFromEnvironment.
Mat3 rotation(const Vec3& axis, double angle) {
    const double c = std::cos(angle), s = std::sin(angle), t = 1.0 - c;
    const Vec3 a = normalize(axis);
    Mat3 m;
    m.m = {{{t * a.x * a.x + c, t * a.x * a.y - s * a.z, t * a.x * a.z + s * a.y},
            {t * a.x * a.y + s * a.z, t * a.y * a.y + c, t * a.y * a.z - s * a.x},
            {t * a.x * a.z - s * a.y, t * a.y * a.z + s * a.x, t * a.z * a.z + c}}};
    return m;
}

// A map whose luminance varies by a factor of four: enough structure to test importance
// sampling, little enough variance for a tight Monte Carlo tolerance.
std::shared_ptr<const EnvironmentMap> moderateMap(std::size_t w, std::size_t h, std::uint32_t seed) {
    UniformRng rng(seed);
    return makeMap(w, h, [&](std::size_t, std::size_t) {
        return Rgb{0.5f + 1.5f * rng.next(), 0.5f + 1.5f * rng.next(), 0.5f + 1.5f * rng.next()};
    });
}

Estimate planeIrradiance(const EnvironmentLight& light, const Vec3f& normal, int n, std::uint32_t seed) {
    LightSet set;
    set.environment = light;
    set.sceneRadius = 1.0f;
    const LightSampler sampler(set);
    Estimate e;
    UniformRng rng(seed);
    for (int i = 0; i < n; ++i) {
        const float u1 = rng.next();
        const std::optional<LightSample> s = sampler.sample({0, 0, 0}, {u1, rng.next()});
        e.add(s ? double(s->radiance.y) * std::max(0.0f, dot(s->wi, normal)) / double(s->pdf) : 0.0);
    }
    return e;
}

TEST(EnvironmentLight, ConstantEnvironmentIrradianceOnAPlaneIsPiL) {
    const Vec3f normal = normalize(Vec3f{1, 2, 3});
    const Estimate e = planeIrradiance(EnvironmentLight(Rgb{0.5f, 2.0f, 1.0f}), normal, 1 << 18, 41);
    const double expected = std::numbers::pi * 2.0;
    EXPECT_LT(e.standardError(), 0.004 * expected);
    EXPECT_NEAR(e.mean(), expected, 5.0 * e.standardError());
}

TEST(EnvironmentLight, UniformImageRotatedGivesPiLToo) {
    // The image path (distribution, Jacobian, rotation) must reproduce the constant case.
    const auto map = makeMap(32, 16, [](std::size_t, std::size_t) { return Rgb{2.0f, 2.0f, 2.0f}; });
    const EnvironmentLight light(map, rotation({1, 1, 0}, 0.7));
    const Estimate e = planeIrradiance(light, normalize(Vec3f{-1, 0.5f, 2}), 1 << 18, 42);
    const double expected = std::numbers::pi * 2.0;
    EXPECT_LT(e.standardError(), 0.004 * expected);
    EXPECT_NEAR(e.mean(), expected, 5.0 * e.standardError());
}

TEST(EnvironmentLight, ImportanceSamplingPdfIntegratesToOneOverTheSphere) {
    const EnvironmentLight light(moderateMap(16, 8, 43), rotation({0.3, 1, -0.2}, 2.1));
    // E[4 pi pdf(w)] over uniformly distributed directions w is the integral of pdf.
    Estimate e;
    UniformRng rng(44);
    for (int i = 0; i < 1 << 18; ++i) e.add(4.0 * std::numbers::pi * light.pdf(sampleUniformSphere(rng.next2())));
    EXPECT_LT(e.standardError(), 0.003);
    EXPECT_NEAR(e.mean(), 1.0, 5.0 * e.standardError());
}

TEST(EnvironmentLight, SampledDirectionsFollowLuminanceTimesSolidAnglePerPixel) {
    constexpr std::size_t w = 8, h = 4;
    UniformRng pixels(45);
    const auto map = makeMap(w, h, [&](std::size_t x, std::size_t y) {
        if (x == 5 && y == 1) return Rgb{};  // never sampled
        return Rgb{4.0f * pixels.next(), 4.0f * pixels.next(), 4.0f * pixels.next()};
    });
    const EnvironmentLight light(map);
    // Expected probabilities from first principles: luminance times the pixel's solid angle,
    // (2 pi / w) (cos theta_top - cos theta_bottom).
    std::vector<double> p(w * h);
    double total = 0.0;
    for (std::size_t y = 0; y < h; ++y)
        for (std::size_t x = 0; x < w; ++x) {
            const double t0 = std::numbers::pi * double(y) / h, t1 = std::numbers::pi * double(y + 1) / h;
            p[y * w + x] = luminance(map->pixel(x, y)) * (std::cos(t0) - std::cos(t1));
            total += p[y * w + x];
        }
    for (double& x : p) x /= total;
    std::vector<std::uint64_t> counts(w * h);
    UniformRng rng(46);
    for (int i = 0; i < 200000; ++i) {
        const std::optional<LightSample> s = light.sample({0, 0, 0}, rng.next2(), 1.0f);
        ASSERT_TRUE(s);
        const Vec2 uv = EnvironmentMap::directionToUv(Vec3(s->wi));
        const std::size_t x = std::min(std::size_t(uv.x * w), w - 1), y = std::min(std::size_t(uv.y * h), h - 1);
        ASSERT_EQ(s->radiance, map->pixel(x, y));
        ++counts[y * w + x];
    }
    EXPECT_EQ(counts[1 * w + 5], 0u);
    const lights_test::ChiSquare c = lights_test::chiSquare(counts, p);
    EXPECT_EQ(c.degreesOfFreedom, w * h - 2);
    EXPECT_LT(c.statistic, lights_test::chiSquareCritical(c.degreesOfFreedom));
}

TEST(EnvironmentLight, SamplePdfAndRadianceEqualTheLookupOfTheSampledDirection) {
    LightSet set;
    set.environment = EnvironmentLight(moderateMap(24, 12, 47), rotation({1, -2, 0.5}, -1.3));
    set.pointLights.push_back(PointLight({0, 5, 0}, {30, 30, 30}));  // selection probability < 1
    set.sceneRadius = 3.0f;
    const LightSampler sampler(set);
    const std::uint32_t environmentIndex = 1;
    const Vec3f point{0.5f, 0.2f, -0.1f};
    ASSERT_LT(sampler.selectionProbability(environmentIndex, point, {}), 0.99f);
    UniformRng rng(48);
    int environmentSamples = 0;
    for (int i = 0; i < 20000; ++i) {
        const float u1 = rng.next();
        const std::optional<LightSample> s = sampler.sample(point, {u1, rng.next()});
        ASSERT_TRUE(s);
        if (s->lightIndex != environmentIndex) continue;
        ++environmentSamples;
        ASSERT_FALSE(s->isDelta);
        ASSERT_TRUE(std::isinf(s->distance));
        ASSERT_NEAR(length(s->wi), 1.0f, 1e-6f);
        ASSERT_EQ(sampler.pdfEnvironment(point, {}, s->wi), s->pdf);
        ASSERT_EQ(sampler.environmentRadiance(s->wi), s->radiance);
        ASSERT_EQ(sampler.environment()->pdf(s->wi) * sampler.selectionProbability(environmentIndex, point, {}),
                  s->pdf);
    }
    EXPECT_GT(environmentSamples, 1000);
}

TEST(EnvironmentMap, MappingPutsTheImageCentreAtMinusZAndTheTopRowUp) {
    // Pixel (x, y) holds the colour (x, y, 1), so a lookup tells which pixel it read.
    const auto map = makeMap(9, 5, [](std::size_t x, std::size_t y) { return Rgb{float(x), float(y), 1.0f}; });
    const EnvironmentLight light(map);
    EXPECT_EQ(light.radiance({0, 0, -1}), (Rgb{4, 2, 1}));  // the centre pixel
    EXPECT_EQ(light.radiance({0, 1, 0}).y, 0.0f);           // straight up: row 0
    EXPECT_EQ(light.radiance({0, -1, 0}).y, 4.0f);          // straight down: the last row
    EXPECT_EQ(light.radiance({1, 0, 0}), (Rgb{6, 2, 1}));   // +x: u = 0.75, right of centre
    EXPECT_EQ(light.radiance({-1, 0, 0}), (Rgb{2, 2, 1}));  // -x: u = 0.25
    EXPECT_EQ(light.radiance({0, 0, 1}), (Rgb{0, 2, 1}));   // +z: the seam, wrapped to column 0
    EXPECT_EQ(light.radiance({-0.0f, 0, 1}), (Rgb{0, 2, 1}));
    EXPECT_EQ(light.radiance({0, 0, -5}), (Rgb{4, 2, 1}));  // length does not matter
    // Straight up or down has no density (sin theta = 0) but still has radiance.
    EXPECT_EQ(light.pdf({0, 1, 0}), 0.0f);
    EXPECT_EQ(light.radiance({0, 0, 0}), Rgb{});
    EXPECT_EQ(light.pdf({std::nanf(""), 0, 1}), 0.0f);

    UniformRng rng(49);
    for (int i = 0; i < 1000; ++i) {
        const Vec2 uv{rng.next(), 0.001 + 0.998 * rng.next()};
        const Vec2 back = EnvironmentMap::directionToUv(EnvironmentMap::uvToDirection(uv));
        EXPECT_NEAR(back.x, uv.x, 1e-12);
        EXPECT_NEAR(back.y, uv.y, 1e-12);
    }
    const Vec3 up = EnvironmentMap::uvToDirection({0.3, 0.0});
    EXPECT_NEAR(up.y, 1.0, 1e-15);
}

// All sampled directions of a map that is black but for one pixel.
std::vector<Vec3f> samplesOfSinglePixel(std::size_t px, std::size_t py, const Mat3& worldFromEnvironment) {
    const auto map = makeMap(9, 5, [&](std::size_t x, std::size_t y) {
        return x == px && y == py ? Rgb{100, 50, 25} : Rgb{};
    });
    const EnvironmentLight light(map, worldFromEnvironment);
    std::vector<Vec3f> directions;
    UniformRng rng(50);
    for (int i = 0; i < 5000; ++i) {
        const std::optional<LightSample> s = light.sample({0, 0, 0}, rng.next2(), 1.0f);
        if (!s) continue;
        EXPECT_EQ(s->radiance, (Rgb{100, 50, 25}));
        directions.push_back(s->wi);
    }
    return directions;
}

TEST(EnvironmentLight, SingleBrightPixelIsSampledInItsDirection) {
    // The centre pixel of 9 x 5 spans phi in [-20, 20] degrees and theta in [72, 108]: every
    // direction in it is within acos(sin 72 cos 20) = 26.6 degrees of -z.
    const std::vector<Vec3f> centre = samplesOfSinglePixel(4, 2, Mat3::identity());
    EXPECT_EQ(centre.size(), 5000u);
    const float cosMax = std::sin(72.0f * kPi / 180.0f) * std::cos(20.0f * kPi / 180.0f);
    for (const Vec3f& w : centre) ASSERT_GE(dot(w, Vec3f{0, 0, -1}), cosMax - 1e-6f);
    // Pixel (4, 0) of the top row: theta <= 36 degrees, around +y.
    const std::vector<Vec3f> top = samplesOfSinglePixel(4, 0, Mat3::identity());
    EXPECT_EQ(top.size(), 5000u);
    for (const Vec3f& w : top) ASSERT_GE(w.y, std::cos(36.0f * kPi / 180.0f) - 1e-6f);
}

TEST(EnvironmentLight, RotationTurnsTheImage) {
    // 90 degrees about +y takes the image's -z (its centre) to world -x.
    const Mat3 quarterTurn = Mat3::fromColumns({0, 0, -1}, {0, 1, 0}, {1, 0, 0});
    EXPECT_EQ(quarterTurn * Vec3(0, 0, -1), Vec3(-1, 0, 0));
    const float cosMax = std::sin(72.0f * kPi / 180.0f) * std::cos(20.0f * kPi / 180.0f);
    const std::vector<Vec3f> directions = samplesOfSinglePixel(4, 2, quarterTurn);
    EXPECT_EQ(directions.size(), 5000u);
    for (const Vec3f& w : directions) ASSERT_GE(dot(w, Vec3f{-1, 0, 0}), cosMax - 1e-6f);

    const auto map = makeMap(9, 5, [](std::size_t x, std::size_t y) {
        return x == 4 && y == 2 ? Rgb{1, 1, 1} : Rgb{};
    });
    const EnvironmentLight light(map, quarterTurn);
    EXPECT_EQ(light.radiance({-1, 0, 0}), (Rgb{1, 1, 1}));
    EXPECT_EQ(light.radiance({0, 0, -1}), Rgb{});
    EXPECT_GT(light.pdf({-1, 0, 0}), 0.0f);
    EXPECT_EQ(light.pdf({0, 0, -1}), 0.0f);
}

TEST(EnvironmentLight, PowerIsTheFluxThroughTheBoundingSphere) {
    const double r = 2.0, l = luminance(Rgb{1.0f, 2.0f, 0.5f});
    const double expected = 4.0 * std::numbers::pi * std::numbers::pi * r * r * l;
    EXPECT_NEAR(EnvironmentLight(Rgb{1.0f, 2.0f, 0.5f}).power(r), expected, 1e-9 * expected);
    const auto uniform = makeMap(7, 3, [](std::size_t, std::size_t) { return Rgb{1.0f, 2.0f, 0.5f}; });
    EXPECT_NEAR(EnvironmentLight(uniform).power(r), expected, 1e-9 * expected);
}

TEST(EnvironmentLight, RejectsBadImagesRadianceAndRotations) {
    EXPECT_THROW(EnvironmentLight(Rgb{1, -1, 1}), Error);
    EXPECT_THROW(EnvironmentLight(std::shared_ptr<const EnvironmentMap>()), Error);
    const auto map = makeMap(4, 2, [](std::size_t, std::size_t) { return Rgb{1, 1, 1}; });
    Mat3 scale = Mat3::identity();
    scale(1, 1) = 2.0;
    EXPECT_THROW(EnvironmentLight(map, scale), MathError);
    const Mat3 mirror = Mat3::fromColumns({-1, 0, 0}, {0, 1, 0}, {0, 0, 1});
    EXPECT_THROW(EnvironmentLight(map, mirror), MathError);
    EXPECT_NO_THROW(EnvironmentLight(map, rotation({1, 2, 3}, 1.0)));

    EXPECT_THROW(EnvironmentMap(4, 2, std::vector<Rgb>(7)), Error);
    EXPECT_THROW(EnvironmentMap(0, 2, std::vector<Rgb>()), Error);
    std::vector<Rgb> pixels(8, Rgb{1, 1, 1});
    pixels[1 * 4 + 3].y = std::nanf("");
    try {
        EnvironmentMap bad(4, 2, pixels);
        FAIL() << "a NaN pixel was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("pixel (3, 1)"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace versor
