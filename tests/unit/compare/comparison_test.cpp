// One pair compared in memory: the channel sets a comparison takes, leaves out and assumes.
#include "renderer/compare/comparison.h"

#include <gtest/gtest.h>

#include "renderer/compare/html_report.h"

namespace versor {
namespace {

// A 16 x 16 image with the given channels; colour 0.5 with a little variation, variance
// channels 1e-4, A = `alpha`.
Image image(std::vector<std::string> names, float alpha = 1.0f) {
    Image result(16, 16, names);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x)
            for (int c = 0; c < result.channelCount(); ++c) {
                const std::string& name = names[std::size_t(c)];
                result.at(x, y, c) = name == "A"                     ? alpha
                                     : name.starts_with("variance.") ? 1e-4f
                                                                     : 0.5f + 0.01f * float(x);
            }
    return result;
}

const std::vector<std::string> kRgb{"R", "G", "B"};
const std::vector<std::string> kRgba{"R", "G", "B", "A"};
const ComparePair kPair{"a.exr", std::nullopt, "test.exr", "ref.exr"};

const SetComparison* findSet(const PairComparison& p, const std::string& name) {
    for (const SetComparison& s : p.sets)
        if (s.set.name == name) return &s;
    return nullptr;
}

TEST(Comparison, AnAlphaOnlyOneImageHasIsComparedAgainstOpaque) {
    // A test whose coverage is 0.5 against a reference without alpha: idiff fails it, so must we.
    const PairComparison half = compareImagePair(image(kRgba, 0.5f), image(kRgb), kPair, {});
    EXPECT_EQ(half.status, CompareStatus::Failure);
    ASSERT_NE(findSet(half, "A"), nullptr);
    EXPECT_EQ(findSet(half, "A")->verdict.verdict, Verdict::Failure);
    EXPECT_TRUE(half.notCompared.empty());
    ASSERT_EQ(half.notes.size(), 1u);
    EXPECT_EQ(half.notes[0], "ref.exr has no alpha channel A: compared against A = 1 (opaque; idiff would use 0)");
    // Opaque everywhere matches, the other way round too, and the note stays.
    const PairComparison opaque = compareImagePair(image(kRgb), image(kRgba, 1.0f), kPair, {});
    EXPECT_EQ(opaque.status, CompareStatus::Match);
    ASSERT_NE(findSet(opaque, "A"), nullptr);
    ASSERT_EQ(opaque.notes.size(), 1u);
    EXPECT_NE(opaque.notes[0].find("test.exr has no alpha channel A"), std::string::npos);
    // Asked for by name, it is compared the same way instead of being a mismatch.
    CompareOptions onlyAlpha;
    onlyAlpha.channelSets = {"A"};
    EXPECT_EQ(compareImagePair(image(kRgba, 0.5f), image(kRgb), kPair, onlyAlpha).status, CompareStatus::Failure);
}

TEST(Comparison, StatisticalModeComparesAnAlphaOnlyOneImageHas) {
    CompareOptions options;
    options.statistical = true;
    std::vector<std::string> withVariance = kRgb;
    for (const char* c : {"variance.R", "variance.G", "variance.B"}) withVariance.push_back(c);
    std::vector<std::string> withVarianceAndAlpha = withVariance;
    withVarianceAndAlpha.push_back("A");
    const PairComparison p = compareImagePair(image(withVarianceAndAlpha, 0.5f), image(withVariance), kPair, options);
    EXPECT_EQ(p.status, CompareStatus::Failure);
    ASSERT_NE(findSet(p, "A"), nullptr);
    EXPECT_EQ(findSet(p, "A")->verdict.verdict, Verdict::Failure);
    EXPECT_TRUE(findSet(p, "rgb")->statistical.has_value());
}

TEST(Comparison, StatisticalModeSaysWhichSetsItLeftOutAndWhy) {
    CompareOptions options;
    options.statistical = true;
    options.thumbnails = true;
    std::vector<std::string> names = kRgba;
    for (const char* c : {"variance.R", "variance.G", "variance.B", "Z"}) names.push_back(c);
    std::vector<std::string> withoutZ(names.begin(), names.end() - 1);
    const PairComparison p = compareImagePair(image(names), image(withoutZ), kPair, options);
    EXPECT_EQ(p.status, CompareStatus::Match);
    EXPECT_EQ(p.notCompared, (std::vector<std::string>{"Z"}));  // only the test has it
    EXPECT_EQ(p.leftOut, (std::vector<std::string>{"A"}));      // both have it
    EXPECT_TRUE(p.notes.empty());
    CompareRun run{"test.exr", "ref.exr", {p}, p.status};
    const std::string html = htmlReport(run, options);
    EXPECT_NE(html.find("not compared (only one image has them): Z</p>"), std::string::npos);
    EXPECT_NE(html.find("the statistical test judges colour; name them with --channels to compare them by "
                        "thresholds): A</p>"),
              std::string::npos);
    // The threshold columns of a set judged statistically show no percentages.
    const std::size_t row = html.find("<tr><td>rgb</td>");
    ASSERT_NE(row, std::string::npos);
    const std::string rgbRow = html.substr(row, html.find("</tr>", row) - row);
    EXPECT_EQ(rgbRow.find('%'), std::string::npos) << rgbRow;
    EXPECT_NE(rgbRow.find("&mdash;"), std::string::npos) << rgbRow;
}

}  // namespace
}  // namespace versor
