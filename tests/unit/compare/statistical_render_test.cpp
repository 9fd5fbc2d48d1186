// The statistical comparison validated on real renders: a small scene rendered at a few
// samples per pixel must match its high-spp reference for every seed, and small real changes
// (a light 3% brighter, the ball moved by two pixels, 0.1 units, another material) must fail;
// a light 2% brighter and the ball moved by 0.4 and 1 pixel are shown, not required (since
// issue 16's statistics all three fail too). The
// figures are printed, for the record (run with --gtest_filter='StatisticalRender*').
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <cstdio>

#include "renderer/compare/comparison.h"
#include "renderer/render/sequence_renderer.h"
#include "renderer/scene/scene_loader.h"
#include "tests/unit/image/temp_dir.h"

namespace versor {
namespace {

struct Variant {
    int spp = 16;
    unsigned seed = 1;
    double lamp = 12;            // radiance of the area light
    double ballX = 0;            // the ball's position
    const char* ball = "white";  // the ball's material
};

// A diffuse ball on a floor under an area light and a dim sky, 48 x 48, float EXR with variance.
std::string sceneText(const Variant& v, const std::string& output) {
    return fmt::format(R"({{
  "camera": {{ "position": [0, 1.2, 3.2], "look_at": [0, 0.45, 0], "fov": 40 }},
  "film": {{ "resolution": [48, 48], "spp": {} }},
  "output": {{ "path": "{}", "pixel_type": "float", "aovs": ["variance"] }},
  "render": {{ "seed": {}, "max_depth": 4 }},
  "materials": {{
    "white": {{ "type": "diffuse", "albedo": [0.7, 0.7, 0.7] }},
    "red": {{ "type": "diffuse", "albedo": [0.7, 0.55, 0.55] }},
    "lamp": {{ "type": "emissive", "radiance": [{}, {}, {}] }}
  }},
  "objects": [
    {{ "shape": "rectangle", "material": "white", "scale": 6 }},
    {{ "shape": "sphere", "material": "{}", "translation": [{}, 0.5, 0], "scale": 0.5 }},
    {{ "shape": "rectangle", "material": "lamp", "translation": [0.5, 2.5, 0.5], "rotation": [1, 0, 0, 0], "scale": 0.8 }}
  ],
  "environment": {{ "color": [0.05, 0.06, 0.08] }}
}})",
                       v.spp, output, v.seed, v.lamp, v.lamp, v.lamp, v.ball, v.ballX);
}

class StatisticalRender : public ::testing::Test {
protected:
    static std::string render(const test::TempDir& dir, const Variant& v, const std::string& name) {
        const std::string path = dir.file(name + ".exr");
        renderSequence(loadSceneFromString(sceneText(v, path), name + ".json", dir.path().string()), {});
        return path;
    }
    std::string render(const Variant& v, const std::string& name) { return render(m_dir, v, name); }

    // One 1024-spp reference for the suite (another seed than every test render).
    static void SetUpTestSuite() {
        s_referenceDir = new test::TempDir;
        Variant v;
        v.spp = 1024;
        v.seed = 1000;
        s_reference = render(*s_referenceDir, v, "reference");
    }
    static void TearDownTestSuite() {
        delete s_referenceDir;
        s_referenceDir = nullptr;
    }
    static inline test::TempDir* s_referenceDir = nullptr;
    static inline std::string s_reference;

    PairComparison compare(const std::string& test, const std::string& reference) {
        CompareOptions options;
        options.statistical = true;
        return comparePair({test, std::nullopt, test, reference}, options);
    }

    static const StatisticalResult& figures(const PairComparison& p) { return *p.sets.at(0).statistical; }

    test::TempDir m_dir;
};

TEST_F(StatisticalRender, LowSppRendersMatchTheReferenceForEverySeed) {
    const std::string& reference = s_reference;
    int passes = 0;
    const int seeds = 8;
    for (int seed = 1; seed <= seeds; ++seed) {
        for (const int spp : {4, 16}) {
            Variant v;
            v.spp = spp;
            v.seed = unsigned(seed);
            const PairComparison p = compare(render(v, fmt::format("s{}-{}", seed, spp)), reference);
            ASSERT_EQ(p.error, "");
            const StatisticalResult& r = figures(p);
            std::printf(
                "seed %2d, %2d spp: %s, outliers %3llu / %3llu allowed, min p %.2g (limit %.2g), bias z %.2f "
                "%.2f %.2f (limit %.2f), region z %.2f (limit %.2f)\n",
                seed, spp, std::string(statusName(p.status)).c_str(), (unsigned long long)r.outliers,
                (unsigned long long)r.allowedOutliers, r.smallestP, r.extremeLimit, r.biasZ[0], r.biasZ[1], r.biasZ[2],
                r.biasLimit, r.largestTileZ, r.tileLimit);
            EXPECT_EQ(r.sampleRatioSource, "samplesPerPixel");
            passes += p.status == CompareStatus::Match;
        }
    }
    std::printf("passed %d of %d\n", passes, 2 * seeds);
    EXPECT_EQ(passes, 2 * seeds);
}

TEST_F(StatisticalRender, SmallRealChangesFail) {
    const std::string& reference = s_reference;
    struct Change {
        const char* name;
        Variant variant;
    };
    std::vector<Change> changes;
    for (const double gain : {1.02, 1.03}) {
        Variant v;
        v.lamp *= gain;
        changes.push_back({gain == 1.03 ? "light +3%" : "light (other gain)", v});
    }
    for (const double dx : {0.02, 0.05, 0.1}) {
        Variant v;
        v.ballX = dx;
        changes.push_back({dx == 0.1 ? "ball moved 0.1" : "ball moved (less)", v});
    }
    Variant red;
    red.ball = "red";
    changes.push_back({"red ball", red});
    int index = 0;
    for (const Change& change : changes) {
        Variant v = change.variant;
        v.spp = 16;
        v.seed = 7;
        const PairComparison p = compare(render(v, fmt::format("change{}", index++)), reference);
        const StatisticalResult& r = figures(p);
        std::printf(
            "%-20s lamp %.3f ball x %.2f: %s, outliers %llu / %llu, min p %.2g, bias z %.2f %.2f %.2f, "
            "region z %.2f (limit %.2f)\n",
            change.name, v.lamp, v.ballX, std::string(statusName(p.status)).c_str(), (unsigned long long)r.outliers,
            (unsigned long long)r.allowedOutliers, r.smallestP, r.biasZ[0], r.biasZ[1], r.biasZ[2], r.largestTileZ,
            r.tileLimit);
        const std::string name = change.name;
        if (name.find("other") == std::string::npos && name.find("less") == std::string::npos) {
            EXPECT_EQ(p.status, CompareStatus::Failure) << change.name;
        }
    }
}

}  // namespace
}  // namespace versor
