// The chi-square harness itself: its p-values against tabulated chi-square quantiles, and its
// verdicts on counts that do and do not fit.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tests/unit/sampling/chi_square.h"

namespace versor {
namespace {

TEST(ChiSquareHarness, PValuesMatchTabulatedQuantiles) {
    // Q(1, x) = exp(-x) exactly (2 degrees of freedom).
    EXPECT_NEAR(chi_square::upperIncompleteGammaQ(1.0, 3.0), std::exp(-3.0), 1e-12);
    // The 0.95 quantiles of chi-square with 1, 10 and 1000 degrees of freedom.
    EXPECT_NEAR(chi_square::upperIncompleteGammaQ(0.5, 3.841459 / 2), 0.05, 1e-6);
    EXPECT_NEAR(chi_square::upperIncompleteGammaQ(5.0, 18.307038 / 2), 0.05, 1e-6);
    EXPECT_NEAR(chi_square::upperIncompleteGammaQ(500.0, 1074.679449 / 2), 0.05, 1e-5);
    // And the 0.999 quantile with 100.
    EXPECT_NEAR(chi_square::upperIncompleteGammaQ(50.0, 149.449252 / 2), 0.001, 1e-7);
}

TEST(ChiSquareHarness, PoolsSparseCellsAndRejectsSamplesWhereTheDensityIsZero) {
    // Two cells expecting 2 and 3 pool into one expecting 5.
    const chi_square::Outcome pooled = chi_square::testCounts({100, 95, 2, 3}, {100, 100, 2, 3});
    EXPECT_EQ(pooled.degreesOfFreedom, 2);
    EXPECT_NEAR(pooled.statistic, 0.25, 1e-12);
    EXPECT_FALSE(pooled.rejected());
    const chi_square::Outcome impossible = chi_square::testCounts({100, 100, 1}, {100, 101, 0});
    EXPECT_TRUE(impossible.rejected());
    EXPECT_NE(impossible.describe().find("density is zero"), std::string::npos);
    EXPECT_TRUE(chi_square::testCounts({1000, 1200}, {1100, 1100}).rejected());
}

}  // namespace
}  // namespace versor
