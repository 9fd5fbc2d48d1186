// The statistical test's building blocks on known answers, and the test itself on synthetic
// noisy images whose noise is exactly what their variance channels say.
#include "renderer/compare/statistical_test.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace versor {
namespace {

TEST(StatisticalTest, NormalQuantileKnownValues) {
    EXPECT_NEAR(twoSidedNormalQuantile(0.05), 1.959963985, 1e-8);
    EXPECT_NEAR(twoSidedNormalQuantile(0.01), 2.575829304, 1e-8);
    EXPECT_NEAR(twoSidedNormalQuantile(1e-9), 6.109410204, 1e-7);
    EXPECT_EQ(twoSidedNormalQuantile(1.0), 0.0);
}

TEST(StatisticalTest, StudentKnownValues) {
    EXPECT_NEAR(twoSidedStudentQuantile(0.05, 10), 2.228138852, 1e-7);
    EXPECT_NEAR(twoSidedStudentQuantile(0.01, 3), 5.840909310, 1e-6);
    EXPECT_NEAR(twoSidedStudentP(2.0, 5), 0.1019394788, 1e-9);  // closed form for odd dof
    EXPECT_NEAR(twoSidedStudentP(1.0, 1), 0.5, 1e-12);          // Cauchy: P(|T| > 1) = 1/2
    // Fractional (Welch-Satterthwaite) degrees of freedom lie between their neighbours.
    const double between = twoSidedStudentQuantile(1e-3, 7.5);
    EXPECT_GT(between, twoSidedStudentQuantile(1e-3, 8));
    EXPECT_LT(between, twoSidedStudentQuantile(1e-3, 7));
    // Many degrees of freedom, and infinitely many, are the normal.
    EXPECT_NEAR(twoSidedStudentQuantile(1e-6, 1e9), twoSidedNormalQuantile(1e-6), 1e-9);
    EXPECT_NEAR(twoSidedStudentQuantile(1e-6, 1e5), twoSidedNormalQuantile(1e-6), 1e-3);
    EXPECT_EQ(twoSidedStudentP(INFINITY, 4), 0.0);
}

TEST(StatisticalTest, BinomialQuantileKnownValues) {
    // Binomial(10, 0.5): P(X > 8) = 11/1024 = 0.0107, P(X > 9) = 1/1024.
    EXPECT_EQ(binomialUpperQuantile(10, 0.5, 0.011), 8u);
    EXPECT_EQ(binomialUpperQuantile(10, 0.5, 0.01), 9u);
    EXPECT_EQ(binomialUpperQuantile(10, 0.5, 1e-4), 10u);
    EXPECT_EQ(binomialUpperQuantile(0, 0.5, 0.01), 0u);
    // Large n, where (1 - p)^n underflows: close to the normal approximation's 10000 + 3.72 * 99.5.
    const std::uint64_t k = binomialUpperQuantile(1'000'000, 0.01, 1e-4);
    EXPECT_GT(k, 10'330u);
    EXPECT_LT(k, 10'400u);
}

// A 64 x 64 reference of mean `level` with variance `variance` per pixel, and a test image
// drawn with the given noise around `level * gain`.
struct Pair {
    Image test{64, 64, {"R", "G", "B", "variance.R", "variance.G", "variance.B"}};
    Image reference{64, 64, {"R", "G", "B", "variance.R", "variance.G", "variance.B"}};
};

Pair noisyPair(unsigned seed, double gain, double testVariance, double referenceVariance) {
    Pair pair;
    std::mt19937 rng(seed);
    std::normal_distribution<double> normal;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            for (int c = 0; c < 3; ++c) {
                const double level = 0.2 + 0.6 * x / 63.0;
                pair.reference.at(x, y, c) = float(level + std::sqrt(referenceVariance) * normal(rng));
                pair.test.at(x, y, c) = float(level * gain + std::sqrt(testVariance) * normal(rng));
                pair.reference.at(x, y, c + 3) = float(referenceVariance);
                pair.test.at(x, y, c + 3) = float(testVariance);
            }
    return pair;
}

const ChannelSet kRgb{"rgb", {"R", "G", "B"}};

TEST(StatisticalTest, PureNoisePassesForEverySeed) {
    int passes = 0;
    for (unsigned seed = 1; seed <= 20; ++seed) {
        const Pair pair = noisyPair(seed, 1.0, 4e-3, 1e-4);
        const StatisticalResult r = statisticalTest(pair.test, pair.reference, "ref.exr", kRgb, {});
        passes += r.verdict.verdict == Verdict::Match;
        EXPECT_TRUE(r.testVariance);
        EXPECT_EQ(r.sampleRatioSource, "variance");
        EXPECT_NEAR(r.sampleRatio, 40.0, 1e-3);
    }
    EXPECT_EQ(passes, 20);
}

TEST(StatisticalTest, AOnePercentGainFailsOnTheBias) {
    const Pair pair = noisyPair(3, 1.01, 4e-3, 1e-4);
    const StatisticalResult r = statisticalTest(pair.test, pair.reference, "ref.exr", kRgb, {});
    ASSERT_EQ(r.verdict.verdict, Verdict::Failure);
    EXPECT_EQ(r.verdict.findings[0].metric, "statistical-bias");
    EXPECT_LE(r.outliers, r.allowedOutliers);  // no single pixel tells
}

TEST(StatisticalTest, APatchOfChangedPixelsFailsOnTheOutliers) {
    Pair pair = noisyPair(4, 1.0, 4e-3, 1e-4);
    // 1% of the pixels 0.25 higher (4 standard errors), the rest untouched; the bias over the
    // whole image stays small.
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 10; ++x)
            for (int c = 0; c < 3; ++c) pair.test.at(x, y, c) += c == 0 ? 0.25f : -0.25f;
    const StatisticalResult r = statisticalTest(pair.test, pair.reference, "ref.exr", kRgb, {});
    EXPECT_EQ(r.verdict.verdict, Verdict::Failure);
    EXPECT_GT(r.outliers, r.allowedOutliers);
    EXPECT_GT(r.ratios[0], 1.0f);
}

TEST(StatisticalTest, OneWildPixelFailsOnTheExtreme) {
    Pair pair = noisyPair(5, 1.0, 4e-3, 1e-4);
    pair.test.at(20, 30, 1) += 1.0f;  // 15 standard errors
    const StatisticalResult r = statisticalTest(pair.test, pair.reference, "ref.exr", kRgb, {});
    ASSERT_EQ(r.verdict.verdict, Verdict::Failure);
    EXPECT_EQ(r.verdict.findings[0].metric, "statistical-extreme");
    EXPECT_EQ(r.smallestX, 20);
    EXPECT_EQ(r.smallestY, 30);
}

TEST(StatisticalTest, ZeroVarianceIsFlooredNotInfinitelyStrict) {
    Pair pair = noisyPair(6, 1.0, 0, 0);
    pair.test = pair.reference;
    // A half-float rounding difference (2^-11 relative) on a pixel whose samples all agreed.
    pair.test.at(0, 0, 0) *= 1.0f + 1.0f / 2048;
    const StatisticalResult r = statisticalTest(pair.test, pair.reference, "ref.exr", kRgb, {});
    EXPECT_EQ(r.verdict.verdict, Verdict::Match);
}

TEST(StatisticalTest, SampleCountsScaleTheReferenceVarianceWhenTheTestHasNone) {
    Pair pair = noisyPair(7, 1.0, 4e-3, 1e-4);
    Image plain(64, 64, {"R", "G", "B"});
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            for (int c = 0; c < 3; ++c) plain.at(x, y, c) = pair.test.at(x, y, c);
    StatisticalOptions options;
    const StatisticalResult blind = statisticalTest(plain, pair.reference, "ref.exr", kRgb, options);
    EXPECT_EQ(blind.verdict.verdict, Verdict::Failure);  // the test's noise unknown: it looks wrong
    options.testSamples = 16;
    options.referenceSamples = 640;
    const StatisticalResult scaled = statisticalTest(plain, pair.reference, "ref.exr", kRgb, options);
    EXPECT_EQ(scaled.sampleRatioSource, "samplesPerPixel");
    EXPECT_EQ(scaled.verdict.verdict, Verdict::Match);
}

TEST(StatisticalTest, AReferenceTooNoisyToJudgeByIsRefused) {
    const Pair pair = noisyPair(8, 1.0, 4e-3, 1e-4);
    StatisticalOptions options;
    options.testSamples = 16;
    options.referenceSamples = 32;
    EXPECT_THROW(statisticalTest(pair.test, pair.reference, "ref.exr", kRgb, options), NoisyReferenceError);
    options.referenceSamples = 64;
    EXPECT_NO_THROW(statisticalTest(pair.test, pair.reference, "ref.exr", kRgb, options));
    options.testSamples = 65;
    try {
        statisticalTest(pair.test, pair.reference, "ref.exr", kRgb, options);
        FAIL() << "no error";
    } catch (const NoisyReferenceError& e) {
        EXPECT_NE(std::string(e.what()).find("the reference ref.exr has 64 samples per pixel, too noisy"),
                  std::string::npos)
            << e.what();
    }
}

TEST(StatisticalTest, AReferenceWithoutVarianceIsAMismatch) {
    const Image plain(4, 4, {"R", "G", "B"});
    try {
        statisticalTest(plain, plain, "ref.exr", kRgb, {});
        FAIL() << "no error";
    } catch (const ChannelMismatchError& e) {
        EXPECT_NE(std::string(e.what()).find("ref.exr has no variance channels"), std::string::npos) << e.what();
    }
}

// An adaptively sampled test: its pixels took 16 or 1024 samples (its spp channel says which)
// and carry no variance of their own, against a 4096-sample reference. Its noise is what each
// pixel's own count makes it.
Image adaptiveTest(unsigned seed, double sampleVariance, bool withCounts) {
    Image test(64, 64,
               withCounts ? std::vector<std::string>{"R", "G", "B", "spp"} : std::vector<std::string>{"R", "G", "B"});
    std::mt19937 rng(seed);
    std::normal_distribution<double> normal;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            const double n = (x + y) % 2 ? 16 : 1024;
            for (int c = 0; c < 3; ++c) test.at(x, y, c) = float(0.5 + std::sqrt(sampleVariance / n) * normal(rng));
            if (withCounts) test.at(x, y, 3) = float(n);
        }
    return test;
}

TEST(StatisticalTest, AnAdaptiveRendersPixelsAreJudgedByTheirOwnSampleCounts) {
    constexpr double kSampleVariance = 0.04;
    Image reference(64, 64, {"R", "G", "B", "variance.R", "variance.G", "variance.B"});
    std::mt19937 rng(99);
    std::normal_distribution<double> normal;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            for (int c = 0; c < 3; ++c) {
                reference.at(x, y, c) = float(0.5 + std::sqrt(kSampleVariance / 4096) * normal(rng));
                reference.at(x, y, c + 3) = float(kSampleVariance / 4096);
            }
    // The header's samplesPerPixel of an adaptive render is the most any pixel took.
    StatisticalOptions options;
    options.testSamples = 1024;
    options.referenceSamples = 4096;
    int passes = 0;
    for (unsigned seed = 1; seed <= 10; ++seed) {
        const StatisticalResult r =
            statisticalTest(adaptiveTest(seed, kSampleVariance, true), reference, "ref.exr", kRgb, options);
        passes += r.verdict.verdict == Verdict::Match;
        EXPECT_EQ(r.sampleRatioSource, "spp");
        EXPECT_NEAR(r.sampleRatio, (4096.0 / 16 + 4096.0 / 1024) / 2, 1e-9);
    }
    EXPECT_GE(passes, 9);
    // Without the counts, the 16-sample pixels look 8 times as far off as the header says.
    const StatisticalResult blind =
        statisticalTest(adaptiveTest(1, kSampleVariance, false), reference, "ref.exr", kRgb, options);
    EXPECT_EQ(blind.sampleRatioSource, "samplesPerPixel");
    EXPECT_EQ(blind.verdict.verdict, Verdict::Failure);
}

}  // namespace
}  // namespace versor
