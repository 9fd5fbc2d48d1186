// The statistical comparison's verdicts on a fixed set of real renders, so that a regression of
// its statistics fails here: the Cornell box at 64x64, 64-spp renders of four seeds against one
// 256-spp reference must all match (the statistics before issue 16 failed all four
// with "statistical-bias ... z = 4.1-5.6": weighing each difference by the reference's own
// noise estimate biased the image-wide sum), and the same scene with its light 2% brighter
// must fail. The full calibration is benchmarks/statistical_calibration.py.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "renderer/compare/comparison.h"
#include "renderer/render/sequence_renderer.h"
#include "renderer/scene/scene_loader.h"
#include "tests/unit/image/temp_dir.h"

namespace versor {
namespace {

const std::string kScenes = std::string(VERSOR_SOURCE_DIR) + "/scenes";

std::string cornellText() {
    std::ifstream file(kScenes + "/cornell-box.json");
    std::stringstream text;
    text << file.rdbuf();
    return text.str();
}

// The Cornell box at 64x64 with a variance layer, `spp` samples and `seed`; `lightText`
// replaces the light's radiance.
std::string render(const test::TempDir& dir, const std::string& name, int spp, unsigned seed,
                   const std::string& lightText = "[17, 12, 4]") {
    std::string text = cornellText();
    const std::string light = "\"radiance\": [17, 12, 4]";
    EXPECT_NE(text.find(light), std::string::npos);
    text.replace(text.find(light), light.size(), "\"radiance\": " + lightText);
    Scene scene = loadSceneFromString(text, "cornell-box.json", kScenes);
    scene.output.width = scene.output.height = 64;
    scene.output.samplesPerPixel = spp;
    scene.output.aovs = FilmOptions{};
    scene.output.aovs.variance = true;
    scene.output.preview = false;
    scene.output.path = dir.file(name + ".exr");
    scene.render.seed = seed;
    renderSequence(scene, {});
    return scene.output.path;
}

PairComparison compare(const std::string& test, const std::string& reference) {
    CompareOptions options;
    options.statistical = true;
    return comparePair({test, std::nullopt, test, reference}, options);
}

TEST(StatisticalVerdicts, SameSceneRendersMatchAndABrighterLightFails) {
    const test::TempDir dir;
    const std::string reference = render(dir, "reference", 256, 1000);
    for (const unsigned seed : {1u, 3u, 4u, 5u}) {
        const PairComparison p = compare(render(dir, fmt::format("seed{}", seed), 64, seed), reference);
        ASSERT_EQ(p.error, "");
        const StatisticalResult& r = *p.sets.at(0).statistical;
        EXPECT_EQ(p.status, CompareStatus::Match)
            << "seed " << seed << ": " << p.sets[0].verdict.findings.at(0).text << " (bias t " << r.biasZ[0] << " "
            << r.biasZ[1] << " " << r.biasZ[2] << ", region t " << r.largestTileZ << ")";
    }
    const PairComparison brighter = compare(render(dir, "brighter", 64, 9, "[17.34, 12.24, 4.08]"), reference);
    ASSERT_EQ(brighter.status, CompareStatus::Failure);
    bool bias = false;
    for (const Finding& f : brighter.sets.at(0).verdict.findings) bias |= f.metric == "statistical-bias";
    EXPECT_TRUE(bias) << "a light 2% brighter is a bias over the whole image";
}

TEST(StatisticalVerdicts, AReferenceWithFewerSamplesThanTheTestIsRefused) {
    const test::TempDir dir;
    const PairComparison p = compare(render(dir, "test", 128, 1), render(dir, "reference", 64, 2));
    EXPECT_EQ(p.status, CompareStatus::Failure);
    EXPECT_NE(p.error.find("has 64 samples per pixel, too noisy"), std::string::npos) << p.error;
    EXPECT_NE(p.error.find("at least as many as the test (128)"), std::string::npos) << p.error;
}

}  // namespace
}  // namespace versor
