// Chi-square tests of light sampling against each light's pdf (tests/unit/sampling/chi_square.h):
// a triangle area light sampled by area and by solid angle (spherical triangle), and the
// environment, constant and importance-sampled from an image, a sphere light's cone and a disk
// light's disc, each with a self-check that the same samples reject a deliberately wrong
// density; and a sun's disc. Point, spot and parallel
// directional lights are deltas: they have one direction and a probability, which
// tests/unit/lights checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

#include "renderer/lights/area_light.h"
#include "renderer/lights/directional_light.h"
#include "renderer/lights/disk_light.h"
#include "renderer/lights/environment_light.h"
#include "renderer/lights/sphere_light.h"
#include "renderer/lights/spherical_triangle.h"
#include "renderer/math/frame.h"
#include "renderer/math/mat3.h"
#include "renderer/math/quaternion.h"
#include "renderer/math/rotation_matrix.h"
#include "tests/unit/sampling/chi_square.h"

namespace versor {
namespace {

constexpr std::size_t kSamples = 400000;

// A two-sided light (so no direction is declined for facing away), large and close enough to
// the receivers below that area and solid-angle sampling differ visibly.
EmissiveTriangle testTriangle() {
    EmissiveTriangle t;
    t.p0 = {-1.0f, 1.0f, -0.5f};
    t.p1 = {1.5f, 1.2f, -0.2f};
    t.p2 = {0.2f, 0.8f, 1.4f};
    t.radiance = {1.0f, 1.0f, 1.0f};
    t.twoSided = true;
    return t;
}

// Where the ray from p along unit w meets the triangle, if it does (Moller-Trumbore, double).
std::optional<Vec3f> hitTriangle(const EmissiveTriangle& t, const Vec3f& p, const Vec3f& w) {
    const Vec3 e1 = Vec3(t.p1) - Vec3(t.p0), e2 = Vec3(t.p2) - Vec3(t.p0), d(w);
    const Vec3 q = cross(d, e2);
    const double det = dot(e1, q);
    if (std::abs(det) < 1e-12) return std::nullopt;
    const Vec3 s = Vec3(p) - Vec3(t.p0);
    const double b1 = dot(s, q) / det;
    const Vec3 r = cross(s, e1);
    const double b2 = dot(d, r) / det, distance = dot(e2, r) / det;
    if (b1 < 0.0 || b2 < 0.0 || b1 + b2 > 1.0 || distance <= 0.0) return std::nullopt;
    return Vec3f(Vec3(p) + d * distance);
}

chi_square::Sampler areaLightSampler(const AreaLight& light, const Vec3f& p) {
    return [&light, p](const Vec2f& u) -> std::optional<Vec3f> {
        const std::optional<LightSample> s = light.sample(p, u);
        if (!s) return std::nullopt;
        return s->wi;
    };
}

// The density pdf() gives the point of the light a direction hits, zero for a miss.
chi_square::Density areaLightDensity(const AreaLight& light, const Vec3f& p) {
    return [&light, p](const Vec3f& w) -> double {
        const std::optional<Vec3f> hit = hitTriangle(light.triangle(), p, w);
        return hit ? light.pdf(p, *hit) : 0.0;
    };
}

// Rings around the direction of the light's centroid.
chi_square::Grid gridTowards(const AreaLight& light, const Vec3f& p) { return {normalize(light.centroid() - p)}; }

// Integrating a density with a triangle's edges through the cells needs fine steps: Simpson's
// rule on a step converges only linearly.
constexpr int kEdgeSteps = 32;

TEST(LightChiSquare, AreaLightSampledByAreaMatchesItsPdf) {
    const AreaLight light(testTriangle(), std::numeric_limits<float>::infinity());
    ASSERT_TRUE(light.samplesByAreaOnly());
    std::uint32_t seed = 40;
    for (const Vec3f p : {Vec3f{0.1f, 0.0f, 0.2f}, Vec3f{2.0f, -1.5f, 1.0f}}) {
        const chi_square::Histogram h =
            chi_square::sampleHistogram(areaLightSampler(light, p), gridTowards(light, p), kSamples, seed++);
        const chi_square::Outcome right = chi_square::test(h, areaLightDensity(light, p), kEdgeSteps);
        EXPECT_FALSE(right.rejected()) << right.describe();
        EXPECT_NEAR(right.integral, 1.0, 2e-3);
        // Self-check: the area density converted to solid angle without the light's cosine
        // (d^2 / A instead of d^2 / (A |cos theta_light|)) must be rejected.
        const chi_square::Outcome wrong = chi_square::test(
            h,
            [&](const Vec3f& w) -> double {
                const std::optional<Vec3f> hit = hitTriangle(light.triangle(), p, w);
                if (!hit) return 0.0;
                const Vec3f d = *hit - p;
                return light.inverseArea() * dot(d, d);
            },
            kEdgeSteps);
        EXPECT_TRUE(wrong.rejected()) << wrong.describe();
    }
}

TEST(LightChiSquare, AreaLightSampledBySolidAngleMatchesItsPdf) {
    const AreaLight light(testTriangle());
    const AreaLight byArea(testTriangle(), std::numeric_limits<float>::infinity());
    std::uint32_t seed = 50;
    for (const Vec3f p : {Vec3f{0.1f, 0.0f, 0.2f}, Vec3f{-0.5f, 0.4f, 0.9f}}) {
        ASSERT_GT(light.solidAngleDensity(p), 0.0f) << "the receiver must be in the spherical-sampling range";
        const chi_square::Histogram h =
            chi_square::sampleHistogram(areaLightSampler(light, p), gridTowards(light, p), kSamples, seed++);
        const chi_square::Outcome right = chi_square::test(h, areaLightDensity(light, p), kEdgeSteps);
        EXPECT_FALSE(right.rejected()) << right.describe();
        EXPECT_NEAR(right.integral, 1.0, 2e-3);
        // Self-check: the by-area density, what pdf() would return if it forgot which way the
        // light samples from this receiver, must be rejected.
        const chi_square::Outcome wrong = chi_square::test(h, areaLightDensity(byArea, p), kEdgeSteps);
        EXPECT_TRUE(wrong.rejected()) << wrong.describe();
    }
}

// Rotation by `angle` radians about `axis`, as worldFromEnvironment.
Mat3 rotation(const Vec3& axis, double angle) { return toMat3(quaternionFromAxisAngle(axis, angle)); }

// A sky: brighter towards the zenith, a small bright sun, a dark band at the horizon, and
// per-pixel variation so that no two rows are alike.
std::shared_ptr<const EnvironmentMap> skyMap(std::size_t w, std::size_t h) {
    std::mt19937 engine(61);
    std::uniform_real_distribution<float> jitter(0.5f, 1.5f);
    std::vector<Rgb> pixels;
    for (std::size_t y = 0; y < h; ++y)
        for (std::size_t x = 0; x < w; ++x) {
            float value = jitter(engine) * (1.0f + 3.0f * float(h - y) / float(h));
            if (y == h / 2) value *= 0.05f;
            if (x == w / 3 && y == h / 4) value = 200.0f;
            pixels.push_back(Rgb{value, 0.8f * value, 0.6f * value});
        }
    return std::make_shared<const EnvironmentMap>(w, h, std::move(pixels));
}

chi_square::Sampler environmentSampler(const EnvironmentLight& light) {
    return [&light](const Vec2f& u) -> std::optional<Vec3f> {
        const std::optional<LightSample> s = light.sample({0.0f, 0.0f, 0.0f}, u, 1.0f);
        if (!s) return std::nullopt;
        return s->wi;
    };
}

TEST(LightChiSquare, EnvironmentMapImportanceSamplingMatchesItsPdf) {
    const auto map = skyMap(24, 12);
    const EnvironmentLight light(map, rotation({1.0, -2.0, 0.5}, 0.9));
    // Rings around the world's up axis, which the rotation has tipped away from the map's.
    const chi_square::Histogram h =
        chi_square::sampleHistogram(environmentSampler(light), {{0.0f, 1.0f, 0.0f}}, kSamples, 60);
    const chi_square::Outcome right = chi_square::test(
        h, [&](const Vec3f& w) { return light.pdf(w); }, kEdgeSteps);
    EXPECT_FALSE(right.rejected()) << right.describe();
    EXPECT_NEAR(right.integral, 1.0, 2e-3);
    // Self-check: the density of the unrotated map, a rotation forgotten in pdf(), must be
    // rejected.
    const EnvironmentLight unrotated(map);
    const chi_square::Outcome wrong = chi_square::test(
        h, [&](const Vec3f& w) { return unrotated.pdf(w); }, kEdgeSteps);
    EXPECT_TRUE(wrong.rejected()) << wrong.describe();
}

TEST(LightChiSquare, ConstantEnvironmentSamplesTheSphereUniformly) {
    const EnvironmentLight light(Rgb{1.0f, 1.0f, 1.0f});
    const chi_square::Histogram h =
        chi_square::sampleHistogram(environmentSampler(light), {normalize(Vec3f{0.3f, 0.8f, -0.52f})}, kSamples, 70);
    const chi_square::Outcome right = chi_square::test(h, [&](const Vec3f& w) { return light.pdf(w); });
    EXPECT_FALSE(right.rejected()) << right.describe();
    EXPECT_NEAR(right.integral, 1.0, 1e-3);
    // Self-check: a cosine-weighted density about the up axis must be rejected.
    const chi_square::Outcome wrong =
        chi_square::test(h, [](const Vec3f& w) { return std::abs(w.y) * 0.5 * std::numbers::inv_pi; });
    EXPECT_TRUE(wrong.rejected()) << wrong.describe();
}

// A sun's directions binned by where they fall in its disc: 1 - cos of the angle to the centre
// over that of the edge (its square chord in double, precise even for the real sun's 0.53
// degrees, which the sphere grid above would hold in one cell) in kDiscRings equal bins, times
// kDiscSectors of the angle about the centre. Uniform by solid angle puts 1 / (rings * sectors)
// of the samples in every bin, exactly: no quadrature of the disc's edge.
constexpr int kDiscRings = 20, kDiscSectors = 20;

TEST(LightChiSquare, SunSamplesItsDiscUniformlyBySolidAngle) {
    std::uint32_t seed = 80;
    for (const double diameterDegrees : {0.53, 60.0, 150.0}) {
        const Vec3 centre = -Vec3(normalize(Vec3f{0.4f, -1.0f, 0.3f}));
        const DirectionalLight sun(Vec3f(-centre), {1.0f, 1.0f, 1.0f},
                                   float(diameterDegrees * std::numbers::pi / 180.0));
        const double halfAngle = 0.5 * diameterDegrees * std::numbers::pi / 180.0;
        const double edge = 1.0 - std::cos(halfAngle);
        const Frame frame = Frame::fromNormal(Vec3f(centre));
        std::vector<double> observed(kDiscRings * kDiscSectors, 0.0);
        std::vector<double> thetaOfRing(kDiscRings + 1);  // for the self-check
        for (int r = 0; r <= kDiscRings; ++r) thetaOfRing[r] = std::acos(1.0 - edge * r / kDiscRings);
        int outside = 0;
        std::mt19937 engine(seed++);
        const auto uniform = [&] { return float(engine() >> 8) * 0x1p-24f; };
        for (std::size_t n = 0; n < kSamples; ++n) {
            const float u0 = uniform();
            const std::optional<LightSample> s = sun.sample({0.0f, 0.0f, 0.0f}, {u0, uniform()}, 1.0f);
            ASSERT_TRUE(s);
            const Vec3 w(s->wi), chord = w - centre;
            const double place = 0.5 * dot(chord, chord) / edge;
            // Float directions carry rounding of ~1e-7 rad: a hair past the edge is the edge.
            if (place > 1.0 + 1e-3) ++outside;
            const Vec3f local = frame.toLocal(s->wi);
            double phi = std::atan2(double(local.y), double(local.x));
            if (phi < 0.0) phi += 2.0 * std::numbers::pi;
            const int ring = std::min(int(place * kDiscRings), kDiscRings - 1);
            const int sector = std::min(int(phi / (2.0 * std::numbers::pi) * kDiscSectors), kDiscSectors - 1);
            observed[ring * kDiscSectors + sector] += 1.0;
        }
        EXPECT_EQ(outside, 0) << diameterDegrees << " degrees";
        const std::vector<double> uniformExpected(observed.size(), double(kSamples) / double(observed.size()));
        const chi_square::Outcome right = chi_square::testCounts(observed, uniformExpected);
        EXPECT_FALSE(right.rejected()) << diameterDegrees << " degrees: " << right.describe();
        // Self-check: directions uniform in the angle from the centre instead of in solid angle
        // (too many near the centre) must be rejected.
        std::vector<double> byAngle(observed.size());
        for (int r = 0; r < kDiscRings; ++r)
            for (int k = 0; k < kDiscSectors; ++k)
                byAngle[r * kDiscSectors + k] =
                    double(kSamples) * (thetaOfRing[r + 1] - thetaOfRing[r]) / halfAngle / kDiscSectors;
        const chi_square::Outcome wrong = chi_square::testCounts(observed, byAngle);
        EXPECT_TRUE(wrong.rejected()) << diameterDegrees << " degrees: " << wrong.describe();
    }
}

template <typename Light>
chi_square::Sampler shapeLightSampler(const Light& light, const Vec3f& p) {
    return [&light, p](const Vec2f& u) -> std::optional<Vec3f> {
        const std::optional<LightSample> s = light.sample(p, u);
        if (!s) return std::nullopt;
        return s->wi;
    };
}

TEST(LightChiSquare, SphereLightSamplesItsConeUniformly) {
    const SphereLight light({0.2f, 1.0f, -0.3f}, 0.5f, {1.0f, 1.0f, 1.0f});
    std::uint32_t seed = 90;
    // Close (a cone of 42 degrees) and farther (14.5 degrees).
    for (const float distance : {0.75f, 2.0f}) {
        const Vec3f axis = normalize(Vec3f{0.3f, 1.0f, 0.2f});
        const Vec3f p = light.center() - axis * distance;
        // Rings about a pole off the cone's axis: rings about the axis would run along the
        // cone's edge, where the quadrature's error, the same in every cell of that ring, adds up.
        const Vec3f pole = normalize(axis + Vec3f{0.1f, 0.0f, -0.15f});
        const chi_square::Histogram h =
            chi_square::sampleHistogram(shapeLightSampler(light, p), {pole}, kSamples, seed++);
        EXPECT_EQ(h.declined, 0u);
        const chi_square::Outcome right = chi_square::test(
            h, [&](const Vec3f& w) -> double { return light.intersect(p, w, 1e30f) ? light.pdf(p) : 0.0; }, kEdgeSteps);
        EXPECT_FALSE(right.rejected()) << distance << ": " << right.describe();
        EXPECT_NEAR(right.integral, 1.0, 2e-3);
        // Self-check: uniform by area over the visible cap (its area 2 pi r^2 (1 - r / D)),
        // converted to solid angle, must be rejected.
        const double r = light.radius(), capArea = 2.0 * std::numbers::pi * r * r * (1.0 - r / distance);
        const chi_square::Outcome wrong = chi_square::test(
            h,
            [&](const Vec3f& w) -> double {
                const std::optional<float> t = light.intersect(p, w, 1e30f);
                if (!t) return 0.0;
                const Vec3 hit = Vec3(p) + Vec3(w) * double(*t);
                const Vec3 normal = normalize(hit - Vec3(light.center()));
                return double(*t) * double(*t) / (-dot(normal, Vec3(w)) * capArea);
            },
            kEdgeSteps);
        EXPECT_TRUE(wrong.rejected()) << distance << ": " << wrong.describe();
    }
}

TEST(LightChiSquare, DiskLightSampledByAreaMatchesItsPdf) {
    const DiskLight light({0.0f, 1.0f, 0.0f}, {0.2f, -1.0f, 0.1f}, 0.8f, {1.0f, 1.0f, 1.0f});
    std::uint32_t seed = 100;
    for (const Vec3f p : {Vec3f{0.1f, 0.3f, 0.2f}, Vec3f{1.5f, -0.5f, 1.0f}}) {
        const chi_square::Histogram h =
            chi_square::sampleHistogram(shapeLightSampler(light, p), {normalize(light.center() - p)}, kSamples, seed++);
        const auto density = [&](bool withCosine) {
            return [&, withCosine](const Vec3f& w) -> double {
                const std::optional<Vec3f> hit = light.intersect(p, w, 1e30f);
                if (!hit) return 0.0;
                if (withCosine) return light.pdf(p, *hit);
                const Vec3f d = *hit - p;
                return dot(d, d) / light.area();
            };
        };
        const chi_square::Outcome right = chi_square::test(h, density(true), kEdgeSteps);
        EXPECT_FALSE(right.rejected()) << right.describe();
        EXPECT_NEAR(right.integral, 1.0, 2e-3);
        // Self-check: the area density converted without the light's cosine must be rejected.
        const chi_square::Outcome wrong = chi_square::test(h, density(false), kEdgeSteps);
        EXPECT_TRUE(wrong.rejected()) << wrong.describe();
    }
}

}  // namespace
}  // namespace versor
