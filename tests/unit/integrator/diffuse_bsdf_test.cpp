#include "renderer/integrator/diffuse_bsdf.h"

#include <gtest/gtest.h>

#include "renderer/core/error.h"
#include "tests/unit/integrator/bsdf_test_util.h"

namespace versor {
namespace {

using test::integrateSphere;

TEST(DiffuseBsdf, WhiteFurnaceReflectsEverything) {
    const DiffuseBsdf white({1.0f, 1.0f, 1.0f});
    test::RandomDirections random(5);
    for (const Vec3f wo : {test::direction(0, 0), test::direction(60, 10), test::direction(120, 200)}) {
        // Sampled: every weight is the albedo, so E[weight] = 1 with no variance at all.
        double sum = 0.0;
        const int n = 4096;
        for (int i = 0; i < n; ++i) {
            const auto s = white.sample(wo, random.next1D(), random.next2D());
            ASSERT_TRUE(s.has_value());
            EXPECT_GT(s->wi.z * wo.z, 0.0f);  // reflected to wo's side, also from below
            sum += s->weight.y;
        }
        EXPECT_EQ(sum / n, 1.0);
        // Quadrature: integral of f |cos| over the sphere is the albedo. The integrand is
        // continuous (it vanishes at the horizon), so the midpoint rule is accurate to O(h^2).
        const double albedo = integrateSphere([&](Vec3f wi) { return white.eval(wo, wi).x; }, {0, 0, 1}, 512, 512);
        EXPECT_NEAR(albedo, 1.0, 1e-4);
    }
}

TEST(DiffuseBsdf, PdfIntegratesToOneOverTheSphere) {
    const DiffuseBsdf bsdf({0.5f, 0.5f, 0.5f});
    for (const Vec3f wo : {test::direction(10, 0), test::direction(170, 0)}) {
        const double total = integrateSphere([&](Vec3f wi) { return bsdf.pdf(wo, wi); }, {0, 0, 1}, 512, 512);
        EXPECT_NEAR(total, 1.0, 1e-4);
    }
}

TEST(DiffuseBsdf, ScattersNothingAcrossTheSurface) {
    const DiffuseBsdf bsdf({0.5f, 0.5f, 0.5f});
    const Vec3f up = test::direction(30, 0), down = test::direction(140, 90);
    EXPECT_TRUE(isBlack(bsdf.eval(up, down)));
    EXPECT_EQ(bsdf.pdf(up, down), 0.0f);
    EXPECT_FLOAT_EQ(bsdf.eval(up, up).x, 0.5f * up.z / kPi);
}

TEST(DiffuseBsdf, CheckRejectsAlbedoOutsideTheUnitRangeAndConstructionClamps) {
    EXPECT_THROW(DiffuseBsdf::checkAlbedo({1.2f, 0.5f, 0.5f}), Error);
    EXPECT_THROW(DiffuseBsdf::checkAlbedo({0.5f, -0.1f, 0.5f}), Error);
    EXPECT_THROW(DiffuseBsdf::checkAlbedo({0.5f, 0.5f, NAN}), Error);
    EXPECT_NO_THROW(DiffuseBsdf::checkAlbedo({0.0f, 1.0f, 0.5f}));
    try {
        DiffuseBsdf::checkAlbedo({1.2f, 0.5f, 0.5f});
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("albedo"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("1.2"), std::string::npos) << e.what();
    }
    // Per-hit construction from an HDR or broken texel never throws and never creates energy.
    EXPECT_EQ(DiffuseBsdf({1.2f, -0.1f, NAN}).albedo(), (Rgb{1.0f, 0.0f, 0.0f}));
}

}  // namespace
}  // namespace versor
