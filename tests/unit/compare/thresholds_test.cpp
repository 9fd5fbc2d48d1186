// idiff's threshold rules on constructed images, and where Versor differs on purpose.
#include "renderer/compare/thresholds.h"

#include <gtest/gtest.h>

#include <cmath>

namespace versor {
namespace {

const std::vector<int> kChannels{0, 1, 2};

// 10 x 10 grey 0.5; `changed` pixels (from the first) get +delta in G.
Image grey(int changed = 0, float delta = 0) {
    Image image(10, 10, {"R", "G", "B"});
    for (float& v : image.data()) v = 0.5f;
    for (int i = 0; i < changed; ++i) image.at(i % 10, i / 10, 1) += delta;
    return image;
}

SetVerdict judge(const Image& test, const Image& reference, const Thresholds& thresholds) {
    const std::vector<std::string> rgb{"R", "G", "B"};
    const ImageMetrics metrics = compareImages(test, reference, rgb);
    return judgeThresholds(metrics, countOverThresholds(test, reference, kChannels, kChannels, thresholds), thresholds);
}

TEST(Thresholds, DefaultsFailAnyDifferenceAboveAMillionth) {
    EXPECT_EQ(judge(grey(), grey(), {}).verdict, Verdict::Match);
    const SetVerdict v = judge(grey(1, 1e-3f), grey(), {});
    EXPECT_EQ(v.verdict, Verdict::Failure);
    ASSERT_FALSE(v.findings.empty());
    EXPECT_EQ(v.findings[0].metric, "fail");
    EXPECT_NE(v.findings[0].text.find("1 pixel (1%) over the fail threshold"), std::string::npos) << v.findings[0].text;
}

TEST(Thresholds, CountsPixelsNotValues) {
    Image test = grey();
    test.at(3, 3, 0) += 0.1f;
    test.at(3, 3, 2) += 0.1f;
    Thresholds t;
    const ThresholdCounts counts = countOverThresholds(test, grey(), kChannels, kChannels, t);
    EXPECT_EQ(counts.pixels, 100u);
    EXPECT_EQ(counts.failPixels, 1u);
}

TEST(Thresholds, FailPercentAllowsAShareOfPixels) {
    Thresholds t;
    t.fail = t.warn = 0.01;
    t.failPercent = 5;
    EXPECT_EQ(judge(grey(6, 0.1f), grey(), t).verdict, Verdict::Failure);  // 6% > 5%
    // 5% is within the share, but those pixels are over the warn threshold: a warning, which
    // idiff would not give (it judges warnings only when some failure is not allowed).
    const SetVerdict within = judge(grey(5, 0.1f), grey(), t);
    EXPECT_EQ(within.verdict, Verdict::Warning);
    EXPECT_EQ(within.findings[0].metric, "warn");
    t.warnPercent = 5;
    EXPECT_EQ(judge(grey(5, 0.1f), grey(), t).verdict, Verdict::Match);
}

TEST(Thresholds, AWarnThresholdExceededIsAWarningEvenWithNoFailure) {
    Thresholds t;
    t.fail = 0.5;
    t.warn = 0.01;
    EXPECT_EQ(judge(grey(1, 0.1f), grey(), t).verdict, Verdict::Warning);
    t.warn = 0.5;
    t.hardWarn = 0.05;
    const SetVerdict hard = judge(grey(1, 0.1f), grey(), t);
    EXPECT_EQ(hard.verdict, Verdict::Warning);
    EXPECT_EQ(hard.findings[0].metric, "hard-warn");
}

TEST(Thresholds, HardFailCatchesOneLargeDifferenceWithinTheShare) {
    Thresholds t;
    t.fail = t.warn = 0.01;
    t.failPercent = t.warnPercent = 10;
    t.hardFail = 0.2;
    EXPECT_EQ(judge(grey(1, 0.1f), grey(), t).verdict, Verdict::Match);
    const SetVerdict v = judge(grey(1, 0.3f), grey(), t);
    EXPECT_EQ(v.verdict, Verdict::Failure);
    EXPECT_EQ(v.findings[0].metric, "hard-fail");
    EXPECT_NE(v.findings[0].text.find("at (0, 0, G)"), std::string::npos) << v.findings[0].text;
}

TEST(Thresholds, AllowFailuresPassesThatManyPixelsByAnyAmount) {
    Thresholds t;
    t.allowFailures = 2;
    t.hardFail = 0.2;
    t.warn = 1.0;  // so that only the failure rule speaks
    EXPECT_EQ(judge(grey(2, 0.3f), grey(), t).verdict, Verdict::Match);
    EXPECT_EQ(judge(grey(3, 0.3f), grey(), t).verdict, Verdict::Failure);
}

TEST(Thresholds, RelativeThresholdIsAgainstTheMeanMagnitude) {
    // |0.6 - 0.5| = 0.1 is 18.2% of the mean magnitude 0.55.
    Thresholds t;
    t.fail = t.warn = 0;
    t.failRelative = t.warnRelative = 0.18;
    EXPECT_EQ(judge(grey(1, 0.1f), grey(), t).verdict, Verdict::Failure);
    t.failRelative = t.warnRelative = 0.19;
    EXPECT_EQ(judge(grey(1, 0.1f), grey(), t).verdict, Verdict::Match);
    // Both must be exceeded: an absolute threshold above the difference passes it.
    t.failRelative = t.warnRelative = 0.18;
    t.fail = t.warn = 0.2;
    EXPECT_EQ(judge(grey(1, 0.1f), grey(), t).verdict, Verdict::Match);
}

TEST(Thresholds, RelativeMseLimits) {
    // 10 of 300 values off by 0.1 on 0.5: relative MSE 10 * 0.01 / (0.25 + 0.01) / 300 = 1.28e-3.
    Thresholds t;
    t.fail = t.warn = 1;
    t.failRelativeMse = 2e-3;
    t.warnRelativeMse = 1e-3;
    const SetVerdict warned = judge(grey(10, 0.1f), grey(), t);
    EXPECT_EQ(warned.verdict, Verdict::Warning);
    EXPECT_EQ(warned.findings[0].metric, "warn-relmse");
    t.failRelativeMse = 1.2e-3;
    EXPECT_EQ(judge(grey(10, 0.1f), grey(), t).verdict, Verdict::Failure);
}

TEST(Thresholds, DifferenceRatiosAreAboveOneExactlyWhereAPixelIsOver) {
    const Image test = grey(3, 0.1f), reference = grey();
    const std::vector<float> ratios = differenceRatios(test, reference, kChannels, kChannels, 0.05, 0);
    ASSERT_EQ(ratios.size(), 100u);
    EXPECT_NEAR(ratios[0], 2.0f, 1e-5);
    EXPECT_EQ(ratios[3], 0.0f);
    const std::vector<float> zero = differenceRatios(test, reference, kChannels, kChannels, 0, 0);
    EXPECT_TRUE(std::isinf(zero[0]));
    EXPECT_EQ(zero[50], 0.0f);
}

}  // namespace
}  // namespace versor
