#include "renderer/denoise/negative_exp.h"

#include <cmath>

#include <gtest/gtest.h>

namespace versor {
namespace {

TEST(NegativeExp, IsWithin2e7OfExpOverTheRangeItCovers) {
    double worst = 0;
    for (float x = 0.0f; x < 87.0f; x += 0.000731f) {
        const double exact = std::exp(-double(x));
        worst = std::max(worst, std::abs(double(negativeExp(x)) - exact) / exact);
    }
    EXPECT_LT(worst, 2e-7);
}

TEST(NegativeExp, IsOneAtZeroAndZeroPastTheSmallestNormal) {
    EXPECT_EQ(negativeExp(0.0f), 1.0f);
    EXPECT_EQ(negativeExp(87.0f), 0.0f);
    EXPECT_EQ(negativeExp(1e4f), 0.0f);
    EXPECT_GT(negativeExp(86.9f), 0.0f);
}

}  // namespace
}  // namespace versor
