#include "renderer/sampling/pixel_sampler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace versor {
namespace {

constexpr std::uint64_t kSeed = 0x5eed;

// The 2D points of one (pixel, slot) over samples [0, n).
std::vector<Vec2f> slotPoints(std::uint32_t x, std::uint32_t y, std::uint32_t slot, std::uint32_t n,
                              std::int32_t frame = 0, std::uint64_t seed = kSeed) {
    std::vector<Vec2f> points;
    for (std::uint32_t i = 0; i < n; ++i) {
        PixelSampler sampler(seed, frame, x, y, i);
        sampler.setDimension(slot);
        points.push_back(sampler.next2D());
    }
    return points;
}

// True when each elementary interval of shape 2^-a x 2^-(k-a), a in [0, k], holds one point.
bool isZeroNet(const std::vector<Vec2f>& points, int k) {
    for (int a = 0; a <= k; ++a) {
        std::vector<int> count(std::size_t(1) << k, 0);
        for (const Vec2f& p : points) {
            // Exact: the values are multiples of 2^-24 and the scales powers of two.
            const auto cx = std::size_t(p.x * float(1u << a));
            const auto cy = std::size_t(p.y * float(1u << (k - a)));
            if (++count[(cx << (k - a)) | cy] > 1) return false;
        }
    }
    return true;
}

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
    double ma = 0, mb = 0;
    for (std::size_t i = 0; i < a.size(); ++i) ma += a[i], mb += b[i];
    ma /= double(a.size());
    mb /= double(b.size());
    double sab = 0, saa = 0, sbb = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        sab += (a[i] - ma) * (b[i] - mb);
        saa += (a[i] - ma) * (a[i] - ma);
        sbb += (b[i] - mb) * (b[i] - mb);
    }
    return sab / std::sqrt(saa * sbb);
}

// The sampler's numbers by their definition, the slow way: slot d's 64-bit key seeds the index
// shuffle, then each coordinate of the shuffled Sobol point is Owen-scrambled on its own.
Vec2f definitionalPoint(std::uint64_t pixelKey, std::uint32_t sampleIndex, std::uint32_t slot) {
    const std::uint64_t key = mixBits64(pixelKey + std::uint64_t(slot + 1) * 0x9e3779b97f4a7c15ULL);
    const std::uint32_t index = nestedUniformScramble(sampleIndex, std::uint32_t(key));
    const SobolPoint p = sobol02(index);
    const std::uint32_t x = nestedUniformScramble(p.x, std::uint32_t(key >> 32));
    const std::uint32_t y = nestedUniformScramble(p.y, std::uint32_t((key * 0xd6e8feb86659fd93ULL) >> 32));
    return {fixedToUnitFloat(x), fixedToUnitFloat(y)};
}

TEST(PixelSampler, NumbersMatchTheirDefinitionBitForBit) {
    // Pins the sequence itself: a faster route to the same numbers must keep every bit, since
    // committed reference images depend on them.
    std::mt19937_64 random(11);
    for (int trial = 0; trial < 2000; ++trial) {
        const std::uint64_t key = random();
        const auto index = std::uint32_t(random());
        PixelSampler sampler(key, index);
        for (std::uint32_t slot = 0; slot < 12; ++slot) {
            const Vec2f expected = definitionalPoint(key, index, slot);
            if (slot % 3 == 0) {
                ASSERT_EQ(sampler.next1D(), expected.x) << "trial " << trial << " slot " << slot;
            } else {
                ASSERT_EQ(sampler.next2D(), expected) << "trial " << trial << " slot " << slot;
            }
        }
    }
}

TEST(PixelSampler, ValuesLieInTheUnitInterval) {
    for (std::uint32_t px = 0; px < 16; ++px) {
        for (std::uint32_t i = 0; i < 64; ++i) {
            PixelSampler sampler(kSeed, 3, px, 2 * px, i);
            for (int d = 0; d < 8; ++d) {
                const float u = sampler.next1D();
                const Vec2f v = sampler.next2D();
                EXPECT_TRUE(u >= 0.0f && u < 1.0f);
                EXPECT_TRUE(v.x >= 0.0f && v.x < 1.0f && v.y >= 0.0f && v.y < 1.0f);
            }
        }
    }
}

TEST(PixelSampler, SameInputsGiveBitIdenticalNumbers) {
    // Samplers made in a different order (as threads would) give the same stream.
    std::vector<float> forward, backward;
    for (std::uint32_t i = 0; i < 32; ++i) {
        PixelSampler s(kSeed, 7, 10, 20, i);
        for (int d = 0; d < 4; ++d) forward.push_back(s.next1D());
    }
    for (std::uint32_t i = 32; i-- > 0;) {
        PixelSampler s(kSeed, 7, 10, 20, i);
        for (int d = 0; d < 4; ++d) backward.push_back(s.next1D());
    }
    for (std::size_t i = 0; i < 32; ++i)
        for (std::size_t d = 0; d < 4; ++d) EXPECT_EQ(forward[i * 4 + d], backward[(31 - i) * 4 + d]);
}

TEST(PixelSampler, EveryKeyComponentChangesTheNumbers) {
    const Vec2f base = PixelSampler(kSeed, 1, 5, 6, 9).next2D();
    EXPECT_NE(base, PixelSampler(kSeed + 1, 1, 5, 6, 9).next2D());
    EXPECT_NE(base, PixelSampler(kSeed, 2, 5, 6, 9).next2D());
    EXPECT_NE(base, PixelSampler(kSeed, -1, 5, 6, 9).next2D());
    EXPECT_NE(base, PixelSampler(kSeed, 1, 6, 6, 9).next2D());
    EXPECT_NE(base, PixelSampler(kSeed, 1, 5, 7, 9).next2D());
    EXPECT_NE(base, PixelSampler(kSeed, 1, 6, 5, 9).next2D());  // x and y are not symmetric
    EXPECT_NE(base, PixelSampler(kSeed, 1, 5, 6, 10).next2D());
    PixelSampler later(kSeed, 1, 5, 6, 9);
    later.next2D();
    EXPECT_NE(base, later.next2D());
}

TEST(PixelSampler, PixelKeyConstructorGivesTheSameStream) {
    const std::uint64_t key = PixelSampler::pixelKey(kSeed, 4, 12, 34);
    for (std::uint32_t i = 0; i < 16; ++i) {
        PixelSampler a(kSeed, 4, 12, 34, i), b(key, i);
        for (int d = 0; d < 6; ++d) {
            ASSERT_EQ(a.next1D(), b.next1D());
            ASSERT_EQ(a.next2D(), b.next2D());
        }
    }
    EXPECT_NE(key, PixelSampler::pixelKey(kSeed, 4, 34, 12));
}

TEST(PixelSampler, SetDimensionRevisitsASlot) {
    PixelSampler a(kSeed, 0, 3, 4, 17);
    a.next1D();
    a.next2D();
    a.next1D();
    EXPECT_EQ(a.dimension(), 3u);
    const Vec2f fourth = a.next2D();
    PixelSampler b(kSeed, 0, 3, 4, 17);
    b.setDimension(3);
    EXPECT_EQ(b.next2D(), fourth);
    EXPECT_EQ(b.sampleIndex(), 17u);
}

TEST(PixelSampler, TwoDimensionalPointsOfAPixelAreStratified) {
    for (int k : {4, 8, 10}) {
        for (std::uint32_t slot : {0u, 1u, 5u}) {
            const auto points = slotPoints(11, 29, slot, 1u << k);
            EXPECT_TRUE(isZeroNet(points, k)) << "k " << k << " slot " << slot;
        }
    }
}

TEST(PixelSampler, OneDimensionalValuesOfAPixelAreStratified) {
    for (std::uint32_t slot : {0u, 3u}) {
        const std::uint32_t n = 512;
        std::vector<int> count(n, 0);
        for (std::uint32_t i = 0; i < n; ++i) {
            PixelSampler sampler(kSeed, 0, 2, 9, i);
            sampler.setDimension(slot);
            ++count[std::size_t(sampler.next1D() * float(n))];
        }
        for (std::uint32_t c = 0; c < n; ++c) EXPECT_EQ(count[c], 1) << "slot " << slot << " stratum " << c;
    }
}

TEST(PixelSampler, PixelsAndSlotsAreDecorrelated) {
    const std::uint32_t n = 4096;
    const auto a = slotPoints(0, 0, 0, n), b = slotPoints(0, 0, 1, n), c = slotPoints(1, 0, 0, n);
    std::vector<double> ax, bx, cx, ay;
    for (std::uint32_t i = 0; i < n; ++i)
        ax.push_back(a[i].x), ay.push_back(a[i].y), bx.push_back(b[i].x), cx.push_back(c[i].x);
    // Independent sequences have |r| ~ 1/sqrt(n) = 0.016; 0.06 is nearly 4 sigma.
    EXPECT_LT(std::abs(correlation(ax, bx)), 0.06);
    EXPECT_LT(std::abs(correlation(ax, cx)), 0.06);
    EXPECT_LT(std::abs(correlation(ax, ay)), 0.06);
    // Different pixels must not simply hold the same points in another order.
    EXPECT_NE(a[0], c[0]);
}

// RMSE over many pixels of the N-sample estimate of a smooth 2D integral.
template <typename Gen>
double integrationRmse(std::uint32_t n, std::uint32_t pixels, Gen&& gen) {
    const double c = std::sqrt(std::numbers::pi) / 2.0 * std::erf(1.0);
    const double exact = c * c;  // integral of exp(-x^2 - y^2) over [0,1]^2
    double sumSq = 0;
    for (std::uint32_t p = 0; p < pixels; ++p) {
        double sum = 0;
        for (std::uint32_t i = 0; i < n; ++i) {
            const Vec2f u = gen(p, i);
            sum += std::exp(-double(u.x) * u.x - double(u.y) * u.y);
        }
        sumSq += (sum / n - exact) * (sum / n - exact);
    }
    return std::sqrt(sumSq / pixels);
}

TEST(PixelSampler, IntegrationErrorFallsFasterThanIndependentSampling) {
    const std::uint32_t pixels = 256;
    auto sobol = [](std::uint32_t p, std::uint32_t i) { return PixelSampler(kSeed, 0, p, 0, i).next2D(); };
    std::mt19937 rng(1234);
    std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
    auto random = [&](std::uint32_t, std::uint32_t) { return Vec2f{uniform(rng), uniform(rng)}; };
    const double sobol64 = integrationRmse(64, pixels, sobol), sobol1024 = integrationRmse(1024, pixels, sobol);
    const double random64 = integrationRmse(64, pixels, random), random1024 = integrationRmse(1024, pixels, random);
    // Independent sampling falls as N^-1/2: 16x the samples gives 4x less error (the band allows
    // for the RMSE's own noise over 256 pixels). Owen-scrambled Sobol on a smooth integrand falls
    // as N^-3/2 (64x; measured 49x); demand well beyond 4x, and beating independent sampling
    // clearly at both counts (about 50x and 700x).
    EXPECT_NEAR(random64 / random1024, 4.0, 1.5);
    EXPECT_GT(sobol64 / sobol1024, 20.0);
    EXPECT_LT(sobol64, random64 / 3.0);
    EXPECT_LT(sobol1024, random1024 / 20.0);
}

}  // namespace
}  // namespace versor
