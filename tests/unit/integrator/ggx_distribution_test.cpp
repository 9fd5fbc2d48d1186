#include "renderer/integrator/ggx_distribution.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/unit/integrator/bsdf_test_util.h"

namespace versor {
namespace {

using test::integrateSphere;

TEST(GgxDistribution, ProjectedNormalDensityIntegratesToOne) {
    // D is smooth and its peak sits at the quadrature's pole, so the midpoint rule is accurate
    // far below the tolerance (measured error < 1e-6 at alpha >= 0.01).
    for (float alpha : {0.01f, 0.1f, 0.5f, 1.0f}) {
        const GgxDistribution ggx(alpha);
        const double total =
            integrateSphere([&](Vec3f h) { return ggx.density(h) * std::max(0.0f, h.z); }, {0, 0, 1}, 1000, 256);
        EXPECT_NEAR(total, 1.0, 1e-4) << alpha;
        EXPECT_FLOAT_EQ(ggx.density({0, 0, 1}), 1.0f / (kPi * alpha * alpha));
    }
}

TEST(GgxDistribution, VisibleNormalDensityIntegratesToOne) {
    // Normalising D_wo needs the right Smith Lambda: integral of max(0, wo.h) D(h) = wo.z / G1(wo).
    for (float alpha : {0.05f, 0.3f, 1.0f}) {
        const GgxDistribution ggx(alpha);
        for (double theta : {0.0, 40.0, 80.0, 89.5}) {
            const Vec3f wo = test::direction(theta, 120);
            const double total =
                integrateSphere([&](Vec3f h) { return ggx.visibleNormalDensity(wo, h); }, {0, 0, 1}, 1000, 512);
            EXPECT_NEAR(total, 1.0, 1e-3) << "alpha " << alpha << " theta " << theta;
        }
    }
}

TEST(GgxDistribution, SampledVisibleNormalsFollowTheirDensity) {
    // Compare moments of sampled h with the same moments under visibleNormalDensity.
    test::RandomDirections random(77);
    for (float alpha : {0.1f, 0.6f}) {
        const GgxDistribution ggx(alpha);
        const Vec3f wo = test::direction(60, 0);
        const int n = 1 << 18;
        double sx = 0, sz = 0, sxx = 0, szz = 0;
        for (int i = 0; i < n; ++i) {
            const Vec3f h = ggx.sampleVisibleNormal(wo, random.next2D());
            ASSERT_NEAR(length(h), 1.0f, 1e-5f);
            ASSERT_GE(h.z, 0.0f);
            sx += h.x, sz += h.z, sxx += double(h.x) * h.x, szz += double(h.z) * h.z;
        }
        const double mx = sx / n, mz = sz / n;
        const double ex =
            integrateSphere([&](Vec3f h) { return h.x * ggx.visibleNormalDensity(wo, h); }, {0, 0, 1}, 1000, 512);
        const double ez =
            integrateSphere([&](Vec3f h) { return h.z * ggx.visibleNormalDensity(wo, h); }, {0, 0, 1}, 1000, 512);
        EXPECT_NEAR(mx, ex, 4.0 * std::sqrt((sxx / n - mx * mx) / n) + 1e-4) << alpha;
        EXPECT_NEAR(mz, ez, 4.0 * std::sqrt((szz / n - mz * mz) / n) + 1e-4) << alpha;
        EXPECT_GT(mx, 0.01);  // visible normals lean towards wo (+x), so the test has teeth
    }
}

TEST(GgxDistribution, MaskingIsOneAtTheNormalAndZeroAtTheHorizon) {
    const GgxDistribution ggx(0.5f);
    EXPECT_EQ(ggx.lambda({0, 0, 1}), 0.0f);
    EXPECT_EQ(ggx.maskingG1({0, 0, 1}), 1.0f);
    EXPECT_EQ(ggx.maskingG1({1, 0, 0}), 0.0f);
    EXPECT_EQ(ggx.maskingShadowingG2({1, 0, 0}, {0, 0, 1}), 0.0f);
    EXPECT_EQ(ggx.density({1, 0, 0}), 0.0f);
    // Height-correlated G2 is at least the uncorrelated product G1 G1 and at most min(G1, G1).
    const Vec3f a = test::direction(70, 0), b = test::direction(50, 180);
    const float g2 = ggx.maskingShadowingG2(a, b);
    EXPECT_GE(g2, ggx.maskingG1(a) * ggx.maskingG1(b));
    EXPECT_LE(g2, std::min(ggx.maskingG1(a), ggx.maskingG1(b)));
    EXPECT_EQ(g2, ggx.maskingShadowingG2(b, a));
}

}  // namespace
}  // namespace versor
