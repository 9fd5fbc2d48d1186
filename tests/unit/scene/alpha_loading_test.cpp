// The principled material's alpha_mode, alpha, alpha_cutoff and double_sided: glTF's meanings,
// Versor's defaults (opaque, double-sided: today's images), and keys that would do nothing in
// the mode given refused at their JSON path.
#include <gtest/gtest.h>

#include <string>
#include <variant>

#include "renderer/scene/scene_loader.h"
#include "tests/unit/scene/scene_test_support.h"

namespace versor {
namespace {

using test::sceneErrorOf;

Scene loadMaterial(const std::string& material) {
    return loadSceneFromString(R"({"camera": {}, "objects": [], "materials": {"p": )" + material + "}}", "t.json", ".");
}

const SurfaceCoverage& coverageOf(const Scene& scene) {
    return std::get<PrincipledMaterial>(scene.materials.at(0).model).coverage;
}

TEST(AlphaLoading, DefaultsAreOpaqueAndDoubleSided) {
    const SurfaceCoverage& c = coverageOf(loadMaterial(R"({"type": "principled"})"));
    EXPECT_EQ(c.alphaMode, AlphaMode::Opaque);
    EXPECT_EQ(c.alpha, 1.0f);
    EXPECT_EQ(c.alphaCutoff, 0.5f);
    EXPECT_TRUE(c.doubleSided) << "Versor's surfaces have always been shaded from both sides";
    EXPECT_FALSE(c.letsRaysThrough());
}

TEST(AlphaLoading, ReadsMaskBlendAndDoubleSided) {
    const SurfaceCoverage& mask =
        coverageOf(loadMaterial(R"({"type": "principled", "alpha_mode": "mask", "alpha": 0.8, "alpha_cutoff": 0.3})"));
    EXPECT_EQ(mask.alphaMode, AlphaMode::Mask);
    EXPECT_EQ(mask.alpha, 0.8f);
    EXPECT_EQ(mask.alphaCutoff, 0.3f);
    EXPECT_TRUE(mask.letsRaysThrough());
    const SurfaceCoverage& blend =
        coverageOf(loadMaterial(R"({"type": "principled", "alpha_mode": "blend", "alpha": 0.25})"));
    EXPECT_EQ(blend.alphaMode, AlphaMode::Blend);
    EXPECT_EQ(blend.alpha, 0.25f);
    const SurfaceCoverage& single = coverageOf(loadMaterial(R"({"type": "principled", "double_sided": false})"));
    EXPECT_EQ(single.alphaMode, AlphaMode::Opaque);
    EXPECT_FALSE(single.doubleSided);
    EXPECT_TRUE(single.letsRaysThrough());
}

TEST(AlphaLoading, BadValuesAreLocatedErrors) {
    struct Case {
        std::string material, pointer, text;
    };
    for (const Case& c : {
             Case{R"({"type": "principled", "alpha_mode": "clip"})", "/materials/p/alpha_mode", "\"mask\""},
             Case{R"({"type": "principled", "alpha_mode": "blend", "alpha": 1.5})", "/materials/p/alpha", "1.5"},
             Case{R"({"type": "principled", "alpha_mode": "mask", "alpha_cutoff": -1})", "/materials/p/alpha_cutoff",
                  "-1"},
             Case{R"({"type": "principled", "alpha": 0.5})", "/materials/p/alpha", "needs \"alpha_mode\""},
             Case{R"({"type": "principled", "alpha_mode": "blend", "alpha_cutoff": 0.5})", "/materials/p/alpha_cutoff",
                  "needs \"alpha_mode\": \"mask\""},
             Case{R"({"type": "principled", "alpha_mode": "mask", "emission": [1, 1, 1]})", "/materials/p/alpha_mode",
                  "must be \"opaque\""},
             Case{R"({"type": "principled", "double_sided": 0})", "/materials/p/double_sided", "true or false"},
         }) {
        SCOPED_TRACE(c.material);
        const SceneError error = sceneErrorOf([&] { loadMaterial(c.material); });
        EXPECT_EQ(error.pointer(), c.pointer);
        EXPECT_NE(error.message().find(c.text), std::string::npos) << error.what();
    }
}

}  // namespace
}  // namespace versor
