#include "renderer/lights/spherical_triangle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "renderer/lights/area_light.h"
#include "renderer/lights/light_sampler.h"
#include "tests/unit/lights/lights_test_support.h"

namespace versor {
namespace {

using lights_test::Estimate;
using lights_test::UniformRng;

const Rgb kWhite{1, 1, 1};

// Independent of the formula under test: the solid angle of the rectangle [0, a] x [0, b] at
// distance c seen from a point on the normal through its corner, atan(ab / (c sqrt(a^2 + b^2 + c^2))).
double cornerRectangleSolidAngle(double a, double b, double c) {
    return std::atan(a * b / (c * std::sqrt(a * a + b * b + c * c)));
}

TEST(SphericalTriangle, SolidAngleOfASquareMatchesTheRectangleFormula) {
    const std::vector<EmissiveTriangle> square = lights_test::squareEmitter(1.0f, 0.5f, kWhite, false);
    const auto omega = [&](const Vec3f& p) {
        return sphericalTriangleSolidAngle(p, square[0].p0, square[0].p1, square[0].p2) +
               sphericalTriangleSolidAngle(p, square[1].p0, square[1].p1, square[1].p2);
    };
    // On the axis: four corner rectangles of 1 x 1 at 0.5.
    EXPECT_NEAR(omega({0, 0, 0}), 4.0 * cornerRectangleSolidAngle(1, 1, 0.5), 1e-6);
    // Below a corner: one 2 x 2 rectangle; below an edge's midpoint: two 1 x 2 ones; from the
    // other side of the plane the same.
    EXPECT_NEAR(omega({1, -1.5f, 1}), cornerRectangleSolidAngle(2, 2, 2), 1e-6);
    EXPECT_NEAR(omega({0, 0.25f, -1}), 2.0 * cornerRectangleSolidAngle(1, 2, 0.25), 1e-6);
    EXPECT_NEAR(omega({0, 1, 0}), 4.0 * cornerRectangleSolidAngle(1, 1, 0.5), 1e-6);
    // Far away: area * cos / d^2.
    EXPECT_NEAR(omega({0, -999.5f, 0}) / (4.0 / 1e6), 1.0, 1e-4);
    // In the plane or at a vertex: nothing.
    EXPECT_EQ(sphericalTriangleSolidAngle({5, 0.5f, 3}, square[0].p0, square[0].p1, square[0].p2), 0.0);
    EXPECT_EQ(sphericalTriangleSolidAngle(square[0].p0, square[0].p0, square[0].p1, square[0].p2), 0.0);
}

// Which of the four midpoint sub-triangles of a triangle a point with weights (b0, b1) is in:
// corner k if its weight exceeds 1/2, else the middle one (3).
std::size_t subTriangle(const Vec2f& b) {
    const float b2 = 1.0f - b.x - b.y;
    if (b.x > 0.5f) return 0;
    if (b.y > 0.5f) return 1;
    if (b2 > 0.5f) return 2;
    return 3;
}

TEST(SphericalTriangle, SamplesAreUniformOverTheSolidAngle) {
    // Each midpoint sub-triangle must be hit in proportion to its own solid angle, which for a
    // near, oblique triangle is far from its quarter of the area.
    const Vec3f p0{-1, 0.3f, -0.5f}, p1{2, 0.4f, -0.2f}, p2{0.2f, 0.5f, 1.5f};
    const Vec3f m01 = (p0 + p1) * 0.5f, m12 = (p1 + p2) * 0.5f, m20 = (p2 + p0) * 0.5f;
    std::uint32_t seed = 70;
    for (const Vec3f& p : {Vec3f{0, 0, 0}, Vec3f{1.8f, 0.1f, -0.1f}, Vec3f{-3, -1, 2}}) {
        const double omega = sphericalTriangleSolidAngle(p, p0, p1, p2);
        const std::vector<double> expected = {sphericalTriangleSolidAngle(p, p0, m01, m20) / omega,
                                              sphericalTriangleSolidAngle(p, m01, p1, m12) / omega,
                                              sphericalTriangleSolidAngle(p, m20, m12, p2) / omega,
                                              sphericalTriangleSolidAngle(p, m01, m12, m20) / omega};
        EXPECT_NEAR(expected[0] + expected[1] + expected[2] + expected[3], 1.0, 1e-6);
        std::vector<std::uint64_t> counts(4);
        UniformRng rng(seed++);
        for (int i = 0; i < 100000; ++i) {
            const std::optional<Vec2f> b = sampleSphericalTriangle(p, p0, p1, p2, rng.next2());
            ASSERT_TRUE(b);
            ASSERT_GE(b->x, 0.0f);
            ASSERT_GE(b->y, 0.0f);
            ASSERT_LE(b->x + b->y, 1.0f + 1e-6f);
            ++counts[subTriangle(*b)];
        }
        const lights_test::ChiSquare c = lights_test::chiSquare(counts, expected);
        EXPECT_EQ(c.degreesOfFreedom, 3u);
        EXPECT_LT(c.statistic, lights_test::chiSquareCritical(c.degreesOfFreedom)) << p.x << " " << p.y << " " << p.z;
    }
}

TEST(SphericalTriangle, DegenerateViewsGiveNoSample) {
    const Vec3f p0{0, 0, 0}, p1{1, 0, 0}, p2{0, 0, 1};
    EXPECT_FALSE(sampleSphericalTriangle({3, 0, 3}, p0, p1, p2, {0.3f, 0.7f}));  // in the plane
    EXPECT_FALSE(sampleSphericalTriangle(p1, p0, p1, p2, {0.3f, 0.7f}));         // at a vertex
}

TEST(AreaLight, SolidAngleDensityIntegratesToOneOverTheTriangle) {
    // Integral of 1/Omega over the triangle's solid angle, as an integral over its area:
    // sum over uniform area samples of (1/Omega) |cos theta_light| / d^2 * area / n = 1.
    const EmissiveTriangle t{{-1, 0.5f, -1}, {1, 0.5f, -1}, {1, 0.5f, 1}, kWhite, false, 0, 0};
    const AreaLight light(t);
    UniformRng rng(71);
    for (const Vec3f& p : {Vec3f{0, 0, 0}, Vec3f{0.5f, 0.2f, -0.5f}, Vec3f{-2, -1, 1}}) {
        const float density = light.solidAngleDensity(p);
        ASSERT_GT(density, 0.0f);
        Estimate e;
        for (int i = 0; i < 200000; ++i) {
            const Vec2f b = sampleUniformTriangle(rng.next2());
            const Vec3 q = Vec3(t.p0) * double(b.x) + Vec3(t.p1) * double(b.y) + Vec3(t.p2) * double(1.0f - b.x - b.y);
            const Vec3 d = q - Vec3(p);
            const double d2 = dot(d, d);
            e.add(double(density) * std::abs(d.y) / std::sqrt(d2) / d2 * double(light.area()));
        }
        EXPECT_LT(e.standardError(), 0.01);
        EXPECT_NEAR(e.mean(), 1.0, 5.0 * e.standardError() + 1e-5);
    }
}

TEST(AreaLight, SolidAngleSamplingOnlyWhereTheTriangleLooksLarge) {
    const EmissiveTriangle t{{-1, 0.5f, -1}, {1, 0.5f, -1}, {1, 0.5f, 1}, kWhite, false, 0, 0};
    const AreaLight light(t), areaOnly(t, std::numeric_limits<float>::infinity());
    EXPECT_GT(light.solidAngleDensity({0, 0, 0}), 0.0f);
    EXPECT_EQ(light.solidAngleDensity({0, -200, 0}), 0.0f);     // ~5e-5 sr: area sampling
    EXPECT_EQ(light.solidAngleDensity({0.5f, 0.5f, 0}), 0.0f);  // in the plane
    EXPECT_EQ(areaOnly.solidAngleDensity({0, 0, 0}), 0.0f);
    EXPECT_FLOAT_EQ(light.solidAngleDensity({0, 0, 0}),
                    float(1.0 / sphericalTriangleSolidAngle({0, 0, 0}, t.p0, t.p1, t.p2)));
}

TEST(AreaLight, SolidAngleSamplePdfEqualsPdfLookupBitForBit) {
    LightSet set;
    set.triangles = lights_test::squareEmitter(1.0f, 0.5f, kWhite, false);
    set.sceneRadius = 2.0f;
    LightSamplerSettings settings;
    settings.minSolidAngle = AreaLight::kDefaultMinSolidAngle;
    const LightSampler sampler(set, settings);
    UniformRng rng(72);
    int spherical = 0, area = 0;
    for (int i = 0; i < 20000; ++i) {
        // Near and far receivers below the light, with and without a normal.
        const float scale = (i % 4 == 0) ? 300.0f : 2.0f;
        const Vec3f ref{scale * (2.0f * rng.next() - 1.0f), -scale * rng.next(), scale * (2.0f * rng.next() - 1.0f)};
        const Vec3f normal = (i % 2 == 0) ? Vec3f{0, 1, 0} : Vec3f{};
        const float u1 = rng.next();
        const std::optional<LightSample> s = sampler.sample(ref, normal, {u1, rng.next()});
        ASSERT_TRUE(s);
        const AreaLight& light = sampler.areaLight(s->lightIndex);
        const float density = light.solidAngleDensity(ref);
        (density > 0.0f ? spherical : area) += 1;
        ASSERT_EQ(sampler.pdfAreaLight(s->lightIndex, ref, normal, s->lightPoint), s->pdf);
        ASSERT_EQ(light.pdf(ref, s->lightPoint) * sampler.selectionProbability(s->lightIndex, ref, normal), s->pdf);
        if (density > 0.0f) {
            // The point a traced ray would hit differs by rounding; the density does not.
            const double t = (0.5 - double(ref.y)) / double(s->wi.y);
            const Vec3f hit = ref + s->wi * float(t);
            ASSERT_EQ(sampler.pdfAreaLight(s->lightIndex, ref, normal, hit), s->pdf);
            ASSERT_EQ(light.pdf(ref, s->lightPoint), density);
        }
        ASSERT_NEAR(length(s->wi), 1.0f, 1e-5f);
        ASSERT_NEAR(s->distance, length(s->lightPoint - ref), 1e-5f * s->distance);
        ASSERT_NEAR(s->lightPoint.y, 0.5f, 1e-5f);
    }
    EXPECT_GT(spherical, 10000);
    EXPECT_GT(area, 2000);
}

}  // namespace
}  // namespace versor
