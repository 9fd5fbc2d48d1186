#include "renderer/sampling/sobol.h"

#include <gtest/gtest.h>

#include <random>
#include <set>
#include <vector>

#include "renderer/sampling/hash.h"

namespace versor {
namespace {

// True when the 2^k points hold exactly one point in each elementary interval of shape
// 2^-a x 2^-(k-a), for every a in [0, k]: the (0,k,2)-net property.
bool isZeroNet(const std::vector<SobolPoint>& points, int k) {
    for (int a = 0; a <= k; ++a) {
        std::vector<int> count(std::size_t(1) << k, 0);
        for (const SobolPoint& p : points) {
            const std::uint32_t cx = a == 0 ? 0 : p.x >> (32 - a);
            const std::uint32_t cy = a == k ? 0 : p.y >> (32 - (k - a));
            if (++count[(cx << (k - a)) | cy] > 1) return false;
        }
    }
    return true;
}

TEST(Sobol, FirstPointsMatchTheKnownSequence) {
    // The (0,2)-sequence starts (0,0), (1/2,1/2), (1/4,3/4), (3/4,1/4), (1/8,5/8), (5/8,1/8).
    const double expected[6][2] = {{0, 0}, {0.5, 0.5}, {0.25, 0.75}, {0.75, 0.25}, {0.125, 0.625}, {0.625, 0.125}};
    for (std::uint32_t i = 0; i < 6; ++i) {
        const SobolPoint p = sobol02(i);
        EXPECT_EQ(p.x * 0x1p-32, expected[i][0]) << "index " << i;
        EXPECT_EQ(p.y * 0x1p-32, expected[i][1]) << "index " << i;
    }
}

TEST(Sobol, SecondCoordinateEqualsTheGeneratorMatrixForEveryIndexBit) {
    // The definition, one matrix column per set index bit, against the superset transform, over indices
    // whose high bytes are set (the sampler's shuffled indices are).
    const auto reference = [](std::uint32_t index) {
        std::uint32_t y = 0;
        for (std::uint32_t v = 0x80000000u; index != 0; index >>= 1, v ^= v >> 1)
            if (index & 1u) y ^= v;
        return y;
    };
    std::mt19937 random(7);
    for (int i = 0; i < 100000; ++i) {
        const std::uint32_t index = random();
        ASSERT_EQ(sobol02(index).y, reference(index)) << index;
    }
    for (int bit = 0; bit < 32; ++bit) EXPECT_EQ(sobol02(1u << bit).y, reference(1u << bit)) << bit;
}

TEST(Sobol, EveryAlignedBlockIsAZeroNet) {
    for (int k : {4, 8, 10}) {
        for (std::uint32_t block : {0u, 1u, 7u, 12345u}) {
            std::vector<SobolPoint> points;
            for (std::uint32_t i = 0; i < (1u << k); ++i) points.push_back(sobol02((block << k) + i));
            EXPECT_TRUE(isZeroNet(points, k)) << "k " << k << " block " << block;
        }
    }
}

TEST(Sobol, OwenScramblingKeepsTheNetProperty) {
    std::mt19937 rng(7);
    for (int trial = 0; trial < 8; ++trial) {
        const std::uint32_t sx = rng(), sy = rng();
        std::vector<SobolPoint> points;
        for (std::uint32_t i = 0; i < 256; ++i) {
            const SobolPoint p = sobol02(i);
            points.push_back({nestedUniformScramble(p.x, sx), nestedUniformScramble(p.y, sy)});
        }
        EXPECT_TRUE(isZeroNet(points, 8));
        EXPECT_NE(points[0].x, 0u);  // the scramble did move the points
    }
}

TEST(Sobol, IndexShuffleMapsTheFirstBlockOntoAnAlignedBlock) {
    std::mt19937 rng(11);
    for (int trial = 0; trial < 8; ++trial) {
        const std::uint32_t seed = rng();
        std::set<std::uint32_t> blocks, indices;
        for (std::uint32_t i = 0; i < 64; ++i) {
            const std::uint32_t j = nestedUniformScramble(i, seed);
            blocks.insert(j >> 6);
            indices.insert(j);
        }
        EXPECT_EQ(blocks.size(), 1u);
        EXPECT_EQ(indices.size(), 64u);
    }
}

TEST(Sobol, PairTablesGiveTheIndexAndItsReversedSecondCoordinate) {
    // One lane's byte tables against the definition they are built from.
    std::mt19937 random(23);
    const auto check = [](std::uint32_t r) {
        const SobolIndexPair<std::uint32_t> pair = sobolIndexPairFromReversed(r);
        EXPECT_EQ(pair.index, reverseBits32(r)) << r;
        EXPECT_EQ(pair.secondReversed, sobol1Reversed(reverseBits32(r))) << r;
    };
    for (int i = 0; i < 100000; ++i) check(std::uint32_t(random()));
    for (int bit = 0; bit < 32; ++bit) check(1u << bit);
    check(0u);
    check(0xffffffffu);
}

TEST(Sobol, ReverseBitsIsAnInvolution) {
    EXPECT_EQ(reverseBits32(1u), 0x80000000u);
    EXPECT_EQ(reverseBits32(0x12345678u), 0x1e6a2c48u);
    std::mt19937 rng(3);
    for (int i = 0; i < 1000; ++i) {
        const std::uint32_t x = rng();
        EXPECT_EQ(reverseBits32(reverseBits32(x)), x);
    }
}

TEST(Sobol, UnitFloatConversionStaysBelowOne) {
    EXPECT_EQ(fixedToUnitFloat(0u), 0.0f);
    EXPECT_LT(fixedToUnitFloat(0xffffffffu), 1.0f);
    EXPECT_EQ(fixedToUnitFloat(0x80000000u), 0.5f);
}

TEST(Hash, CombineDependsOnOrderAndOnEveryWord) {
    const std::uint64_t h = hashCombine(hashCombine(1, 2), 3);
    EXPECT_NE(h, hashCombine(hashCombine(1, 3), 2));
    EXPECT_NE(h, hashCombine(hashCombine(1, 2), 4));
    EXPECT_NE(h, hashCombine(hashCombine(0, 2), 3));
    // Avalanche: neighbouring pixel keys differ in about half of the 64 bits.
    int totalBits = 0;
    for (std::uint64_t x = 0; x < 1000; ++x)
        totalBits += __builtin_popcountll(hashCombine(5, x) ^ hashCombine(5, x + 1));
    EXPECT_NEAR(totalBits / 1000.0, 32.0, 1.0);
}

}  // namespace
}  // namespace versor
