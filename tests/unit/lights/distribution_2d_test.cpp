#include "renderer/lights/distribution_2d.h"

#include <gtest/gtest.h>

#include <vector>

#include "renderer/core/error.h"
#include "tests/unit/lights/lights_test_support.h"

namespace versor {
namespace {

using lights_test::UniformRng;

constexpr std::size_t kWidth = 5, kHeight = 3;

// Row 1 is all zero; cell (2, 0) and (4, 2) are zero too.
const std::vector<float> kWeights = {
    1.0f, 2.0f,  0.0f, 0.5f, 4.0f,  //
    0.0f, 0.0f,  0.0f, 0.0f, 0.0f,  //
    3.0f, 0.25f, 1.5f, 6.0f, 0.0f,
};

TEST(Distribution2D, SampledCellFrequenciesMatchWeights) {
    const Distribution2D d(kWeights, kWidth, kHeight);
    std::vector<std::uint64_t> counts(kWeights.size());
    UniformRng rng(11);
    for (int i = 0; i < 200000; ++i) {
        const Distribution2D::Sample s = d.sample(rng.next2());
        ASSERT_EQ(std::size_t(double(s.point.x) * kWidth), s.x);
        ASSERT_EQ(std::size_t(double(s.point.y) * kHeight), s.y);
        ASSERT_EQ(s.pdf, d.cellPdf(s.x, s.y));
        ASSERT_EQ(s.pdf, d.pdf(s.point));
        ++counts[s.y * kWidth + s.x];
    }
    std::vector<double> p;
    for (float w : kWeights) p.push_back(double(w) / d.weightSum());
    for (std::size_t i = 0; i < kWeights.size(); ++i) {
        if (kWeights[i] == 0.0f) {
            EXPECT_EQ(counts[i], 0u) << "cell " << i;
        }
    }
    const lights_test::ChiSquare c = lights_test::chiSquare(counts, p);
    EXPECT_EQ(c.degreesOfFreedom, 7u);  // 8 cells of positive weight
    EXPECT_LT(c.statistic, lights_test::chiSquareCritical(c.degreesOfFreedom));
}

TEST(Distribution2D, PdfIsWeightOverMeanWeightAndIntegratesToOne) {
    const Distribution2D d(kWeights, kWidth, kHeight);
    EXPECT_EQ(d.width(), kWidth);
    EXPECT_EQ(d.height(), kHeight);
    const double mean = d.weightSum() / double(kWeights.size());
    for (std::size_t y = 0; y < kHeight; ++y)
        for (std::size_t x = 0; x < kWidth; ++x) EXPECT_NEAR(d.cellPdf(x, y), kWeights[y * kWidth + x] / mean, 1e-6);
    // Midpoint rule, 8 x 8 points per cell.
    double integral = 0.0;
    const int mx = 8 * int(kWidth), my = 8 * int(kHeight);
    for (int j = 0; j < my; ++j)
        for (int i = 0; i < mx; ++i)
            integral += d.pdf({(float(i) + 0.5f) / float(mx), (float(j) + 0.5f) / float(my)}) / (mx * my);
    EXPECT_NEAR(integral, 1.0, 1e-6);
    EXPECT_EQ(d.pdf({1.0f, 0.5f}), 0.0f);
    EXPECT_EQ(d.cellPdf(kWidth, 0), 0.0f);
}

TEST(Distribution2D, AllZeroWeightsAreUniform) {
    const Distribution2D d(std::vector<float>(6, 0.0f), 3, 2);
    EXPECT_EQ(d.weightSum(), 0.0);
    for (std::size_t y = 0; y < 2; ++y)
        for (std::size_t x = 0; x < 3; ++x) EXPECT_FLOAT_EQ(d.cellPdf(x, y), 1.0f);
    const Distribution2D::Sample s = d.sample({0.5f, 0.75f});
    EXPECT_EQ(s.x, 1u);
    EXPECT_EQ(s.y, 1u);
}

TEST(Distribution2D, RejectsBadShapesAndWeights) {
    EXPECT_THROW(Distribution2D(std::vector<float>(6, 1.0f), 4, 2), Error);
    EXPECT_THROW(Distribution2D(std::vector<float>{}, 0, 0), Error);
    std::vector<float> w(6, 1.0f);
    w[1 * 3 + 2] = -2.0f;  // column 2, row 1
    try {
        Distribution2D(w, 3, 2);
        FAIL() << "a negative weight was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("cell (2, 1)"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace versor
