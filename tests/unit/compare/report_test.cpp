// The outputs: viridis heat-maps, base64, HTML escaping and the order and content of the
// reports, on a run built by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "renderer/compare/heat_map.h"
#include "renderer/compare/html_report.h"
#include "renderer/compare/json_report.h"
#include "renderer/compare/text_report.h"
#include "renderer/compare/thumbnail.h"

namespace versor {
namespace {

TEST(HeatMap, ViridisEndsAndMiddle) {
    EXPECT_EQ(viridis(0), (std::array<std::uint8_t, 3>{68, 1, 84}));
    EXPECT_EQ(viridis(1), (std::array<std::uint8_t, 3>{253, 231, 37}));
    EXPECT_EQ(viridis(0.5), (std::array<std::uint8_t, 3>{33, 145, 140}));
    EXPECT_EQ(viridis(7), viridis(1));
    EXPECT_EQ(viridis(-1), viridis(0));
    // Ratio 1 (at the threshold) is the middle of the map.
    const std::vector<float> ratios{0.0f, 1.0f, INFINITY};
    const std::vector<std::uint8_t> rgb = heatMapRgb8(ratios);
    EXPECT_EQ(rgb[3], 33);
    EXPECT_EQ(rgb[6], 253);
}

TEST(HeatMap, ShrinkingKeepsTheLargestRatio) {
    std::vector<float> ratios(10 * 4, 0.0f);
    ratios[3 * 10 + 9] = 5.0f;  // one failing pixel in a corner
    int width = 0, height = 0;
    const std::vector<float> small = shrinkRatios(ratios, 10, 4, 3, width, height);
    EXPECT_EQ(width, 3);
    EXPECT_EQ(height, 1);
    EXPECT_EQ(small[2], 5.0f);
}

TEST(Thumbnail, Base64KnownAnswers) {
    const std::string man = "Man", ma = "Ma", m = "M";
    auto bytes = [](const std::string& s) { return std::vector<unsigned char>(s.begin(), s.end()); };
    EXPECT_EQ(base64(bytes(man)), "TWFu");
    EXPECT_EQ(base64(bytes(ma)), "TWE=");
    EXPECT_EQ(base64(bytes(m)), "TQ==");
}

CompareRun handMadeRun() {
    CompareRun run{"out/<t>", "ref", {}, CompareStatus::Failure};
    PairComparison good;
    good.pair = {"a.0001.exr", 1, "out/a.0001.exr", "ref/a.0001.exr"};
    PairComparison bad;
    bad.pair = {"a.0002.exr", 2, "out/a.0002.exr", "ref/a.0002.exr"};
    bad.status = CompareStatus::Failure;
    SetComparison set;
    set.set = {"rgb", {"R", "G", "B"}};
    set.verdict = {Verdict::Failure, {{Verdict::Failure, "fail", "3 pixels <over> & out"}}};
    set.metrics.psnr = INFINITY;
    bad.sets.push_back(set);
    run.pairs = {good, bad};
    return run;
}

TEST(HtmlReport, FailuresFirstAndEverythingEscaped) {
    EXPECT_EQ(escapeHtml("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&#39;");
    const std::string html = htmlReport(handMadeRun(), {});
    EXPECT_LT(html.find("frame 2 (a.0002.exr)"), html.find("frame 1 (a.0001.exr)"));
    EXPECT_NE(html.find("3 pixels &lt;over&gt; &amp; out"), std::string::npos);
    EXPECT_NE(html.find("out/&lt;t&gt;"), std::string::npos);
    EXPECT_EQ(html.find("<t>"), std::string::npos);
}

TEST(HtmlReport, ASummaryTableAtTheTopLinksEveryPair) {
    const std::string html = htmlReport(handMadeRun(), {});
    const std::size_t summary = html.find("<table class=\"summary\">");
    ASSERT_NE(summary, std::string::npos);
    EXPECT_LT(summary, html.find("<section"));
    // One row per pair, the worst first, with its verdict and what decided it.
    EXPECT_NE(html.find("<tr><td><a href=\"#pair0\">frame 2 (a.0002.exr)</a></td><td class=\"verdict failure\">failure"
                        "</td><td>rgb</td><td class=\"verdict\">rgb: fail</td></tr>"),
              std::string::npos);
    EXPECT_NE(html.find("<a href=\"#pair1\">frame 1 (a.0001.exr)</a>"), std::string::npos);
    EXPECT_NE(html.find("id=\"pair0\"><h2>frame 2 (a.0002.exr)"), std::string::npos);
}

TEST(TextReport, VerdictLinesNameFrameSetAndMetric) {
    const std::vector<std::string> lines = verdictLines(handMadeRun());
    ASSERT_EQ(lines.size(), 2u);
    EXPECT_EQ(lines[0], "frame 1 (a.0001.exr): match");
    EXPECT_EQ(lines[1], "frame 2 (a.0002.exr): failure: rgb: fail: 3 pixels <over> & out");
    EXPECT_NE(textTable(handMadeRun()).find("2 pairs: 1 match, 1 failure; overall: failure"), std::string::npos);
}

TEST(JsonReport, NonFiniteNumbersAreStrings) {
    const std::string json = jsonReport(handMadeRun(), {});
    EXPECT_NE(json.find("\"psnr\": \"inf\""), std::string::npos);
    EXPECT_NE(json.find("\"exit_code\": 2"), std::string::npos);
}

}  // namespace
}  // namespace versor
