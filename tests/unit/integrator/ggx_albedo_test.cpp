#include "renderer/integrator/ggx_albedo.h"

#include <gtest/gtest.h>

#include <cmath>

#include "renderer/integrator/ggx_albedo_quadrature.h"

namespace versor {
namespace {

// The shipped table is what its generator computes: a few nodes recomputed, spread over the
// grid, including grazing incidence and the roughest and smoothest rough columns.
TEST(GgxAlbedo, ShippedTableMatchesTheQuadratureAtItsNodes) {
    for (const int j : {1, 9, 20, 31})
        for (const int i : {0, 3, 16, 31}) {
            const double mu = double(i) / (kGgxAlbedoCosines - 1), r = double(j) / (kGgxAlbedoRoughnesses - 1);
            const GgxAlbedo expected = ggxAlbedoByQuadrature(mu, r, 1024);
            const GgxAlbedo shipped = ggxAlbedo(float(mu), float(r));
            EXPECT_NEAR(shipped.a, expected.a, 1e-6) << "mu " << mu << " roughness " << r;
            EXPECT_NEAR(shipped.b, expected.b, 1e-6) << "mu " << mu << " roughness " << r;
        }
}

// Closed forms: a mirror's Fresnel split at the nodes (between them it is interpolated), and
// 1 - ln 2 for alpha = 1 at normal incidence.
TEST(GgxAlbedo, MatchesClosedForms) {
    for (const int node : {0, 10, 31}) {
        const float mu = float(node) / (kGgxAlbedoCosines - 1);
        const GgxAlbedo mirror = ggxAlbedo(mu, 0.0f);
        EXPECT_NEAR(mirror.b, std::pow(1.0 - mu, 5.0), 1e-6);
        EXPECT_NEAR(mirror.total(), 1.0, 1e-6);
    }
    EXPECT_NEAR(ggxAlbedo(1.0f, 1.0f).total(), 1.0 - std::log(2.0), 2e-4);
}

// The averages are those of the interpolated table: the integral of E(mu) 2 mu dmu of the
// lookups equals ggxAverageAlbedo, including between roughness nodes.
TEST(GgxAlbedo, AveragesAreThoseOfTheInterpolant) {
    for (const float r : {0.0f, 0.25f, 0.61f, 1.0f}) {
        double a = 0.0, b = 0.0;
        const int n = 31 * 64;  // midpoints of 64 intervals per table interval
        for (int k = 0; k < n; ++k) {
            const double mu = (k + 0.5) / n;
            const GgxAlbedo e = ggxAlbedo(float(mu), r);
            a += e.a * 2.0 * mu / n;
            b += e.b * 2.0 * mu / n;
        }
        const GgxAlbedo average = ggxAverageAlbedo(r);
        EXPECT_NEAR(average.a, a, 2e-5) << r;
        EXPECT_NEAR(average.b, b, 2e-5) << r;
    }
}

}  // namespace
}  // namespace versor
