#include "renderer/integrator/dielectric_albedo.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "renderer/integrator/dielectric_albedo_quadrature.h"
#include "renderer/integrator/ggx_albedo_quadrature.h"

namespace versor {
namespace {

float etaOn(int side, double ior) { return float(side == 0 ? ior : 1.0 / ior); }

// The shipped table is what its generator computes: nodes recomputed on both sides, spread over
// the grid, including grazing incidence, the lowest and highest ior and the smoothest rough row.
TEST(DielectricAlbedo, ShippedTableMatchesTheQuadratureAtItsNodes) {
    for (const int side : {0, 1})
        for (const int k : {1, 9, 31})
            for (const int j : {1, 8, 15})
                for (const int i : {0, 5, 31}) {
                    const double mu = double(i) / (kDielectricAlbedoCosines - 1);
                    const double r = double(j) / (kDielectricAlbedoRoughnesses - 1);
                    const double ior = dielectricAlbedoIorOf(k);
                    const double expected = roughDielectricAlbedoByQuadrature(mu, r, etaOn(side, ior), 256);
                    EXPECT_NEAR(roughDielectricAlbedo(float(mu), float(ggxAlphaOf(r)), etaOn(side, ior)), expected,
                                2e-6)
                        << "side " << side << " ior " << ior << " roughness " << r << " mu " << mu;
                }
}

// Between the nodes the trilinear interpolation stays within 0.75% of the quadrature up to 80
// degrees of incidence and 1.5% at 87 degrees, off the nodes in every coordinate, across the grid
// and at the figures' indices (measured: 0.52% at worst up to 80 degrees, leaving at roughness
// 0.97; 1.3% at 87 degrees, roughness 0.1, where E climbs steeply to 1 towards grazing incidence).
TEST(DielectricAlbedo, InterpolatesWithinThreeQuartersOfAPercentUpToEightyDegrees) {
    double worst = 0.0, worstToEighty = 0.0;
    for (const int side : {0, 1})
        for (const double ior : {1.33, 1.5, 2.0, 3.1})
            for (const double r : {0.1, 0.3, 0.53, 0.7, 0.97})
                for (const double mu : {0.05, 0.17, 0.5, 0.72, 0.984}) {
                    const double expected = roughDielectricAlbedoByQuadrature(mu, r, etaOn(side, ior), 256);
                    const double looked = roughDielectricAlbedo(float(mu), float(ggxAlphaOf(r)), etaOn(side, ior));
                    worst = std::max(worst, std::abs(looked - expected) / expected);
                    if (mu > 0.1) worstToEighty = std::max(worstToEighty, std::abs(looked - expected) / expected);
                    EXPECT_NEAR(looked, expected, (mu < 0.1 ? 0.015 : 0.0075) * expected)
                        << "side " << side << " ior " << ior << " roughness " << r << " mu " << mu;
                }
    std::printf("dielectric albedo table: worst relative interpolation error %.5f (up to 80 degrees: %.5f)\n", worst,
                worstToEighty);
}

// A smooth interface loses nothing; rough, single scattering loses most from inside (the figures
// scenes/README.md quotes for the uncompensated lobe: 11% and 58% at roughness 1, ior 1.5).
TEST(DielectricAlbedo, IsOneWhenSmoothAndFallsWithRoughness) {
    for (const float mu : {0.0f, 0.4f, 1.0f}) {
        EXPECT_EQ(roughDielectricAlbedo(mu, 0.0f, 1.5f), 1.0f);
        EXPECT_EQ(roughDielectricAlbedo(mu, 0.0f, 1.0f / 1.5f), 1.0f);
    }
    EXPECT_NEAR(roughDielectricAlbedo(1.0f, 1.0f, 1.5f), 0.893, 0.003);
    EXPECT_NEAR(roughDielectricAlbedo(1.0f, 1.0f, 1.0f / 1.5f), 0.417, 0.005);
}

}  // namespace
}  // namespace versor
