#include "renderer/lights/alias_table.h"

#include <gtest/gtest.h>

#include <vector>

#include "renderer/core/error.h"
#include "tests/unit/lights/lights_test_support.h"

namespace versor {
namespace {

using lights_test::UniformRng;

// 40 weights spanning four orders of magnitude, every fifth one zero.
std::vector<double> testWeights() {
    UniformRng rng(21);
    std::vector<double> w(40);
    for (std::size_t i = 0; i < w.size(); ++i) w[i] = i % 5 == 3 ? 0.0 : std::pow(10.0, 4.0 * rng.next());
    return w;
}

std::vector<double> normalized(const std::vector<double>& w) {
    double sum = 0.0;
    for (double x : w) sum += x;
    std::vector<double> p;
    for (double x : w) p.push_back(x / sum);
    return p;
}

TEST(AliasTable, SampledFrequenciesMatchWeights) {
    const std::vector<double> w = testWeights();
    const AliasTable table(w);
    std::vector<std::uint64_t> counts(w.size());
    UniformRng rng(22);
    for (int i = 0; i < 400000; ++i) {
        const AliasTable::Sample s = table.sample(rng.next());
        ASSERT_EQ(s.probability, table.probability(s.index));
        ++counts[s.index];
    }
    for (std::size_t i = 0; i < w.size(); ++i) {
        if (w[i] == 0.0) {
            EXPECT_EQ(counts[i], 0u) << "item " << i;
        }
    }
    const lights_test::ChiSquare c = lights_test::chiSquare(counts, normalized(w));
    EXPECT_LT(c.statistic, lights_test::chiSquareCritical(c.degreesOfFreedom));
}

TEST(AliasTable, ProbabilitiesMatchWeightsAndSumToOne) {
    const std::vector<double> w = testWeights();
    const AliasTable table(w);
    const std::vector<double> p = normalized(w);
    double sum = 0.0;
    for (std::size_t i = 0; i < w.size(); ++i) {
        // Float thresholds leave a relative error of about 2^-24 per bin that feeds an item.
        EXPECT_NEAR(table.probability(i), p[i], 1e-6 * p[i] + 1e-9) << "item " << i;
        sum += table.probability(i);
    }
    EXPECT_NEAR(sum, 1.0, 1e-6);
    EXPECT_EQ(table.probability(w.size()), 0.0f);
}

TEST(AliasTable, ProbabilityIsTheExactShareOfU) {
    // A regular grid of u values, 2^16 per bin: each bin's coin threshold moves at most one grid
    // point between two items, so the share of the grid an item gets is its true probability
    // under continuous u to within (bins feeding it) / M. A probability computed from the weights
    // rather than from the table could not promise that.
    const std::vector<double> w = {0.3, 5.0, 1.0, 0.0, 2.7, 9.0, 0.01};
    const AliasTable table(w);
    const std::size_t m = w.size() << 16;
    std::vector<std::uint64_t> counts(w.size());
    for (std::size_t j = 0; j < m; ++j) ++counts[table.sample(float((double(j) + 0.5) / double(m))).index];
    for (std::size_t i = 0; i < w.size(); ++i)
        EXPECT_NEAR(double(counts[i]) / double(m), table.probability(i), double(w.size()) / double(m)) << "item " << i;
}

TEST(AliasTable, RemainderIsUniformOverEachItemsShare) {
    // The same grid: each of the at most n pieces of [0, 1) that choose an item is stretched
    // over [0, 1), so 16 equal buckets of an item's remainders hold equal counts to within one
    // grid point per piece. A remainder that were not rescaled (u itself, or the in-bin
    // fraction) would pile up in some buckets.
    const std::vector<double> w = {0.3, 5.0, 1.0, 0.0, 2.7, 9.0, 0.01};
    const AliasTable table(w);
    const std::size_t m = w.size() << 16;
    constexpr int kBuckets = 16;
    std::vector<std::vector<std::uint64_t>> buckets(w.size(), std::vector<std::uint64_t>(kBuckets));
    for (std::size_t j = 0; j < m; ++j) {
        const AliasTable::Sample s = table.sample(float((double(j) + 0.5) / double(m)));
        ASSERT_GE(s.remainder, 0.0f);
        ASSERT_LT(s.remainder, 1.0f);
        ++buckets[s.index][std::size_t(s.remainder * kBuckets)];
    }
    for (std::size_t i = 0; i < w.size(); ++i) {
        std::uint64_t total = 0;
        for (const std::uint64_t c : buckets[i]) total += c;
        for (int b = 0; b < kBuckets; ++b)
            EXPECT_NEAR(double(buckets[i][b]), double(total) / kBuckets, double(w.size()) + 1.0)
                << "item " << i << ", bucket " << b;
    }
}

TEST(AliasTable, AllZeroWeightsAreUniform) {
    const AliasTable table(std::vector<double>(5, 0.0));
    EXPECT_EQ(table.weightSum(), 0.0);
    for (std::size_t i = 0; i < 5; ++i) EXPECT_FLOAT_EQ(table.probability(i), 0.2f);
    EXPECT_EQ(table.sample(0.5f).index, 2u);
    EXPECT_EQ(table.sample(1.0f).index, 4u);
}

TEST(AliasTable, RejectsBadWeights) {
    EXPECT_THROW(AliasTable(std::vector<double>{}), Error);
    EXPECT_THROW(AliasTable(std::vector<double>{1.0, -0.5}), Error);
    EXPECT_THROW(AliasTable(std::vector<double>{std::nan("")}), Error);
    EXPECT_THROW(AliasTable(std::vector<double>{1.0, std::numeric_limits<double>::infinity()}), Error);
}

}  // namespace
}  // namespace versor
