#include "renderer/sampling/warp.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "renderer/math/frame.h"

namespace versor {
namespace {

// A regular grid of sample points strictly inside the unit square.
template <typename F>
void forGrid(int n, F&& f) {
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) f(Vec2f{(i + 0.5f) / n, (j + 0.5f) / n});
}

TEST(Warp, ConcentricDiskStaysInsideAndCoversTheDisk) {
    double sumR2 = 0;
    int count = 0;
    forGrid(64, [&](Vec2f u) {
        const Vec2f d = sampleUniformDiskConcentric(u);
        const float r2 = d.x * d.x + d.y * d.y;
        EXPECT_LE(r2, 1.0f + 1e-6f);
        sumR2 += r2;
        ++count;
    });
    // E[r^2] over the uniform unit disk is 1/2; a non-uniform map would miss it.
    EXPECT_NEAR(sumR2 / count, 0.5, 1e-3);
}

TEST(Warp, QuarterPiSinCosIsWithinTwoUlpsOfTheTrueValues) {
    for (int i = -4096; i <= 4096; ++i) {
        const float t = (kPi / 4.0f) * float(i) / 4096.0f;
        const warp_detail::SinCos sc = warp_detail::sinCosQuarterPi(t);
        const double s = std::sin(double(t)), c = std::cos(double(t));
        ASSERT_NEAR(sc.sin, s, 2.0 * std::numeric_limits<float>::epsilon() * std::max(std::abs(s), 1e-30)) << t;
        ASSERT_NEAR(sc.cos, c, 2.0 * std::numeric_limits<float>::epsilon() * c) << t;
    }
}

TEST(Warp, ConcentricDiskMatchesTheMapInDoublePrecision) {
    // Shirley and Chiu's map as written in the paper, with libm's trigonometry.
    const auto reference = [](double ux, double uy) {
        const double ox = 2 * ux - 1, oy = 2 * uy - 1;
        if (ox == 0 && oy == 0) return std::pair<double, double>{0, 0};
        const double pi = std::numbers::pi;
        const double r = std::abs(ox) > std::abs(oy) ? ox : oy;
        const double theta = std::abs(ox) > std::abs(oy) ? pi / 4 * (oy / ox) : pi / 2 - pi / 4 * (ox / oy);
        return std::pair<double, double>{r * std::cos(theta), r * std::sin(theta)};
    };
    forGrid(200, [&](Vec2f u) {
        const Vec2f d = sampleUniformDiskConcentric(u);
        const auto [x, y] = reference(u.x, u.y);
        ASSERT_NEAR(d.x, x, 1e-6) << u.x << " " << u.y;
        ASSERT_NEAR(d.y, y, 1e-6) << u.x << " " << u.y;
    });
}

TEST(Warp, CosineHemisphereIsUnitAndHasExpectedMeanCosine) {
    double sumCos = 0;
    int count = 0;
    forGrid(256, [&](Vec2f u) {
        const Vec3f w = sampleCosineHemisphere(u);
        EXPECT_NEAR(length(w), 1.0f, 1e-5f);
        EXPECT_GE(w.z, 0.0f);
        sumCos += w.z;
        ++count;
    });
    // Under the density cos(theta)/pi, E[cos(theta)] = 2/3.
    EXPECT_NEAR(sumCos / count, 2.0 / 3.0, 2e-4);
}

TEST(Warp, UniformSphereHasZeroMeanAndUnitLength) {
    Vec3 sum;
    int count = 0;
    forGrid(64, [&](Vec2f u) {
        const Vec3f w = sampleUniformSphere(u);
        EXPECT_NEAR(length(w), 1.0f, 1e-5f);
        sum += Vec3(w);
        ++count;
    });
    EXPECT_NEAR(length(sum / double(count)), 0.0, 1e-3);
    EXPECT_FLOAT_EQ(uniformSpherePdf() * 4.0f * kPi, 1.0f);
}

TEST(Warp, TriangleBarycentricsAreValidAndUniform) {
    double sum0 = 0, sum1 = 0;
    int count = 0;
    forGrid(64, [&](Vec2f u) {
        const Vec2f b = sampleUniformTriangle(u);
        EXPECT_GE(b.x, 0.0f);
        EXPECT_GE(b.y, 0.0f);
        EXPECT_LE(b.x + b.y, 1.0f + 1e-6f);
        sum0 += b.x;
        sum1 += b.y;
        ++count;
    });
    // The centroid of a uniformly sampled triangle has barycentrics (1/3, 1/3, 1/3).
    EXPECT_NEAR(sum0 / count, 1.0 / 3.0, 1e-3);
    EXPECT_NEAR(sum1 / count, 1.0 / 3.0, 1e-3);
}

TEST(Frame, IsOrthonormalAndRightHandedAndRoundTrips) {
    forGrid(16, [&](Vec2f u) {
        const Vec3f n = sampleUniformSphere(u);
        const Frame f = Frame::fromNormal(n);
        EXPECT_NEAR(dot(f.tangent, f.bitangent), 0.0f, 1e-5f);
        EXPECT_NEAR(dot(f.tangent, f.normal), 0.0f, 1e-5f);
        EXPECT_NEAR(length(f.tangent), 1.0f, 1e-5f);
        EXPECT_NEAR(length(cross(f.tangent, f.bitangent) - f.normal), 0.0f, 1e-5f);
        const Vec3f v{0.3f, -0.5f, 0.8f};
        EXPECT_NEAR(length(f.toWorld(f.toLocal(v)) - v), 0.0f, 1e-5f);
    });
}

}  // namespace
}  // namespace versor
