#include "renderer/lights/distribution_1d.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "renderer/core/error.h"
#include "tests/unit/lights/lights_test_support.h"

namespace versor {
namespace {

using lights_test::UniformRng;

const std::vector<float> kWeights = {1.0f, 0.0f, 3.0f, 0.5f, 2.0f, 0.0f, 7.0f, 0.25f};

std::vector<double> normalized(const std::vector<float>& w) {
    double sum = 0.0;
    for (float x : w) sum += x;
    std::vector<double> p;
    for (float x : w) p.push_back(double(x) / sum);
    return p;
}

TEST(Distribution1D, SampledFrequenciesMatchWeights) {
    const Distribution1D d(kWeights);
    std::vector<std::uint64_t> discrete(kWeights.size()), continuous(kWeights.size());
    UniformRng rng(1);
    for (int i = 0; i < 200000; ++i) {
        ++discrete[d.sampleDiscrete(rng.next()).index];
        const Distribution1D::ContinuousSample s = d.sampleContinuous(rng.next());
        ASSERT_GE(s.x, 0.0f);
        ASSERT_LT(s.x, 1.0f);
        // The point lies in the bin reported, so its density is that bin's.
        ASSERT_EQ(std::size_t(s.x * float(kWeights.size())), s.index);
        ++continuous[s.index];
    }
    const std::vector<double> p = normalized(kWeights);
    for (const auto* counts : {&discrete, &continuous}) {
        EXPECT_EQ((*counts)[1], 0u);
        EXPECT_EQ((*counts)[5], 0u);
        const lights_test::ChiSquare c = lights_test::chiSquare(*counts, p);
        EXPECT_EQ(c.degreesOfFreedom, 5u);
        EXPECT_LT(c.statistic, lights_test::chiSquareCritical(c.degreesOfFreedom));
    }
}

TEST(Distribution1D, ProbabilitiesMatchWeightsAndPdfIntegratesToOne) {
    const Distribution1D d(kWeights);
    EXPECT_EQ(d.size(), kWeights.size());
    EXPECT_DOUBLE_EQ(d.weightSum(), 13.75);
    const std::vector<double> p = normalized(kWeights);
    double sum = 0.0;
    for (std::size_t i = 0; i < kWeights.size(); ++i) {
        EXPECT_NEAR(d.probability(i), p[i], 1e-7);
        sum += d.probability(i);
    }
    EXPECT_NEAR(sum, 1.0, 1e-6);
    EXPECT_EQ(d.probability(kWeights.size()), 0.0f);
    // Midpoint rule, 64 points per bin: exact for a step function apart from rounding.
    double integral = 0.0;
    const int m = 64 * int(kWeights.size());
    for (int j = 0; j < m; ++j) integral += d.pdf((float(j) + 0.5f) / float(m)) / m;
    EXPECT_NEAR(integral, 1.0, 1e-6);
    EXPECT_EQ(d.pdf(-0.1f), 0.0f);
    EXPECT_EQ(d.pdf(1.0f), 0.0f);
}

TEST(Distribution1D, ContinuousSamplePdfEqualsPdfAtThePoint) {
    // Three bins: the edges 1/3 and 2/3 are not floats, so a careless rounding of the sampled
    // point would put it in the neighbouring bin with another density.
    const Distribution1D d(std::vector<float>{1.0f, 5.0f, 2.0f});
    UniformRng rng(2);
    for (int i = 0; i < 100000; ++i) {
        const Distribution1D::ContinuousSample s = d.sampleContinuous(rng.next());
        ASSERT_EQ(s.pdf, d.pdf(s.x));
    }
    // Points right at the edges of the middle bin.
    for (float u : {0.125f, 0.75f, std::nextafter(0.125f, 0.0f), std::nextafter(0.75f, 0.0f)}) {
        const Distribution1D::ContinuousSample s = d.sampleContinuous(u);
        EXPECT_EQ(s.pdf, d.pdf(s.x)) << "u = " << u;
    }
}

TEST(Distribution1D, DiscreteRemapIsUniformWithinEveryBin) {
    const Distribution1D d(std::vector<float>{1.0f, 2.0f, 5.0f});
    constexpr int kSubBins = 10;
    std::vector<std::vector<std::uint64_t>> counts(3, std::vector<std::uint64_t>(kSubBins));
    UniformRng rng(3);
    for (int i = 0; i < 160000; ++i) {
        const Distribution1D::DiscreteSample s = d.sampleDiscrete(rng.next());
        ASSERT_GE(s.remapped, 0.0f);
        ASSERT_LT(s.remapped, 1.0f);
        ASSERT_EQ(s.probability, d.probability(s.index));
        ++counts[s.index][std::size_t(s.remapped * kSubBins)];
    }
    const std::vector<double> uniform(kSubBins, 1.0 / kSubBins);
    for (const auto& c : counts) {
        const lights_test::ChiSquare chi = lights_test::chiSquare(c, uniform);
        EXPECT_LT(chi.statistic, lights_test::chiSquareCritical(chi.degreesOfFreedom));
    }
    // The remap is the exact linear rescale of u inside its bin: u = 0.5 is the middle of
    // bin 2, which covers [3/8, 1).
    EXPECT_NEAR(d.sampleDiscrete(0.6875f).remapped, 0.5f, 1e-6f);
}

TEST(Distribution1D, AllZeroWeightsFallBackToUniform) {
    const Distribution1D d(std::vector<float>(4, 0.0f));
    EXPECT_EQ(d.weightSum(), 0.0);
    for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(d.probability(i), 0.25f);
    EXPECT_EQ(d.pdf(0.3f), 1.0f);
    EXPECT_EQ(d.sampleDiscrete(0.3f).index, 1u);
    EXPECT_EQ(d.sampleContinuous(0.3f).x, 0.3f);
}

TEST(Distribution1D, ZeroWeightBinsAreNeverChosenEvenAtTheEndsOfU) {
    const Distribution1D d(std::vector<float>{0.0f, 1.0f, 0.0f, 0.0f, 2.0f, 0.0f});
    EXPECT_EQ(d.sampleDiscrete(0.0f).index, 1u);
    EXPECT_EQ(d.sampleDiscrete(std::nextafter(1.0f, 0.0f)).index, 4u);
    EXPECT_EQ(d.sampleDiscrete(1.0f).index, 4u);  // tolerated: samplers may round up to 1
    for (int j = 0; j <= 1 << 16; ++j) {
        const float u = float(j) / float(1 << 16);
        const std::size_t i = d.sampleDiscrete(u).index;
        ASSERT_TRUE(i == 1 || i == 4) << "u = " << u;
        ASSERT_GT(d.sampleContinuous(u).pdf, 0.0f);
    }
}

TEST(Distribution1D, TinyWeightsKeepTheirRelativeProbability) {
    // The CDF is double precision: a bin 1e-30 of the total keeps an accurate probability.
    const Distribution1D d(std::vector<float>{1e-30f, 1.0f});
    EXPECT_NEAR(d.probability(0) / 1e-30f, 1.0f, 1e-6f);
}

TEST(Distribution1D, RejectsNegativeNonFiniteAndEmptyWeights) {
    EXPECT_THROW(Distribution1D(std::vector<float>{}), Error);
    EXPECT_THROW(Distribution1D(std::vector<float>{1.0f, std::numeric_limits<float>::infinity()}), Error);
    try {
        Distribution1D(std::vector<float>{1.0f, 2.0f, -1.0f});
        FAIL() << "a negative weight was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("weight 2 is -1"), std::string::npos) << e.what();
    }
    try {
        Distribution1D(std::vector<float>{std::nanf("")});
        FAIL() << "a NaN weight was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("weight 0 is nan"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace versor
