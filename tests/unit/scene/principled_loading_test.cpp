// The "principled" material: glTF's metallic-roughness parameters read with glTF's defaults, and
// every bad value an error at its JSON path.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <variant>

#include "renderer/core/warnings.h"
#include "renderer/scene/scene_loader.h"
#include "tests/unit/scene/scene_test_support.h"

namespace versor {
namespace {

using test::sceneErrorOf;

Scene loadMaterial(const std::string& material) {
    return loadSceneFromString(R"({"camera": {}, "objects": [], "materials": {"p": )" + material + "}}", "t.json", ".");
}

const PrincipledMaterial& principledOf(const Scene& scene) {
    return std::get<PrincipledMaterial>(scene.materials.at(0).model);
}

TEST(PrincipledLoading, ReadsEveryParameter) {
    const Scene scene = loadMaterial(R"({"type": "principled", "base_color": [0.9, 0.5, 0.1], "metallic": 0.25,
        "roughness": 0.4, "ior": 1.8, "specular": 0.5, "specular_color": [1, 2, 0.5], "transmission": 0.75,
        "clearcoat": 0.5, "clearcoat_roughness": 0.125})");
    const PrincipledParameters& p = principledOf(scene).parameters;
    EXPECT_EQ(p.baseColor, (Rgb{0.9f, 0.5f, 0.1f}));
    EXPECT_EQ(p.metallic, 0.25f);
    EXPECT_EQ(p.roughness, 0.4f);
    EXPECT_EQ(p.ior, 1.8f);
    EXPECT_EQ(p.specular, 0.5f);
    EXPECT_EQ(p.specularColor, (Rgb{1.0f, 2.0f, 0.5f})) << "KHR_materials_specular allows a colour above 1";
    EXPECT_EQ(p.transmission, 0.75f);
    EXPECT_EQ(p.clearcoat, 0.5f);
    EXPECT_EQ(p.clearcoatRoughness, 0.125f);
    EXPECT_TRUE(scene.materials.at(0).isDielectric()) << "a transmitting material keeps its sides, as glass";
}

TEST(PrincipledLoading, EmissionIsTheFactorTimesTheStrengthAndMakesTheMaterialALight) {
    const Scene scene = loadMaterial(R"({"type": "principled", "emission": [1, 0.5, 0], "emission_strength": 4})");
    ASSERT_NE(scene.materials.at(0).emissive(), nullptr);
    EXPECT_EQ(scene.materials.at(0).emissive()->radiance, (Rgb{4.0f, 2.0f, 0.0f}));
    EXPECT_TRUE(scene.materials.at(0).reflects());
    EXPECT_EQ(loadMaterial(R"({"type": "principled", "emission_strength": 4})").materials.at(0).emissive(), nullptr)
        << "a strength of no colour emits nothing";
}

TEST(PrincipledLoading, DefaultsAreGltfs) {
    const PrincipledParameters& p = principledOf(loadMaterial(R"({"type": "principled"})")).parameters;
    const PrincipledParameters defaults;
    EXPECT_EQ(p.baseColor, defaults.baseColor);
    EXPECT_EQ(p.metallic, 0.0f);
    EXPECT_EQ(p.roughness, 0.5f);
    EXPECT_EQ(p.ior, 1.5f);
    EXPECT_EQ(p.specular, 1.0f);
    EXPECT_EQ(p.specularColor, (Rgb{1.0f, 1.0f, 1.0f}));
    EXPECT_EQ(p.transmission, 0.0f);
    EXPECT_EQ(p.clearcoat, 0.0f);
    EXPECT_EQ(p.clearcoatRoughness, 0.0f);
}

TEST(PrincipledLoading, BadValuesAreLocatedErrors) {
    struct Case {
        std::string material, pointer, text;
    };
    for (const Case& c : {
             Case{R"({"type": "principled", "metallic": 1.5})", "/materials/p/metallic", "1.5"},
             Case{R"({"type": "principled", "roughness": -0.1})", "/materials/p/roughness", "-0.1"},
             Case{R"({"type": "principled", "ior": 0.5})", "/materials/p/ior", "0.5"},
             Case{R"({"type": "principled", "transmission": 1.25})", "/materials/p/transmission", "1.25"},
             Case{R"({"type": "principled", "clearcoat": -1})", "/materials/p/clearcoat", "-1"},
             Case{R"({"type": "principled", "clearcoat_roughness": 2})", "/materials/p/clearcoat_roughness", "2"},
             Case{R"({"type": "principled", "clearcoat": "yes"})", "/materials/p/clearcoat", "number"},
             Case{R"({"type": "principled", "base_color": [2, 0, 0]})", "/materials/p/base_color/0", "2"},
             Case{R"({"type": "principled", "metalic": 1})", "/materials/p/metalic", "did you mean \"metallic\"?"},
             Case{R"({"type": "principled", "base_color": [1, 1, 1], "base_color_texture": "x.png"})",
                  "/materials/p/base_color_texture", "not both"},
         }) {
        SCOPED_TRACE(c.material);
        const SceneError error = sceneErrorOf([&] { loadMaterial(c.material); });
        EXPECT_EQ(error.pointer(), c.pointer);
        EXPECT_NE(error.message().find(c.text), std::string::npos) << error.what();
    }
}

// MTL files: Kd with Ks is a plastic (Ks the coat's strength and tint, Ns its roughness), the
// PBR extension's Pr and Pm make a principled material of them, and Ks alone stays a metal.
TEST(PrincipledLoading, MtlPlasticsAndPbrKeysBecomePrincipledMaterials) {
    const std::string dir = std::string(VERSOR_SOURCE_DIR) + "/tests/data/loader";
    CollectingWarningSink sink;
    const ScopedWarningSink scope(sink);
    const Scene scene =
        loadSceneFromString(R"({"camera": {}, "objects": [{"mesh": "mtl_models.obj"}]})", "t.json", dir);
    const auto slot = [&](const std::string& name) -> const Material& {
        const auto& names = scene.meshes.at(0).mesh.materialSlotNames;
        const std::size_t i = std::size_t(std::find(names.begin(), names.end(), name) - names.begin());
        return scene.materials.at(scene.objects.at(0).slotMaterials.at(i));
    };
    const auto* plastic = std::get_if<PrincipledMaterial>(&slot("plastic").model);
    ASSERT_NE(plastic, nullptr);
    EXPECT_EQ(plastic->parameters.baseColor, (Rgb{0.8f, 0.1f, 0.1f}));
    EXPECT_EQ(plastic->parameters.metallic, 0.0f);
    EXPECT_EQ(plastic->parameters.specular, 0.5f);
    EXPECT_EQ(plastic->parameters.specularColor, (Rgb{1.0f, 0.5f, 1.0f}));
    EXPECT_FLOAT_EQ(plastic->parameters.roughness, std::sqrt(std::sqrt(2.0f / 102.0f)));
    EXPECT_EQ(plastic->parameters.ior, 1.4f);
    const auto* pbr = std::get_if<PrincipledMaterial>(&slot("pbr").model);
    ASSERT_NE(pbr, nullptr);
    EXPECT_EQ(pbr->parameters.roughness, 0.3f);
    EXPECT_EQ(pbr->parameters.metallic, 1.0f);
    EXPECT_EQ(pbr->parameters.baseColor, (Rgb{0.9f, 0.8f, 0.7f}));
    EXPECT_TRUE(std::holds_alternative<ConductorMaterial>(slot("chrome").model));
    // Ke with a reflecting Kd: a principled material that also emits, not a bare light.
    const auto* glowing = std::get_if<PrincipledMaterial>(&slot("glowing paint").model);
    ASSERT_NE(glowing, nullptr);
    EXPECT_EQ(glowing->parameters.baseColor, (Rgb{0.5f, 0.5f, 0.5f}));
    ASSERT_TRUE(glowing->emission);
    EXPECT_EQ(glowing->emission->radiance, (Rgb{2.0f, 1.0f, 0.5f}));
    // Sheen has no lobe: the material renders without it, and the loader says so once.
    EXPECT_TRUE(std::holds_alternative<PrincipledMaterial>(slot("velvet").model));
    ASSERT_EQ(sink.warnings().size(), 1u);
    EXPECT_EQ(sink.warnings()[0].path, "/objects/0/mesh");
    EXPECT_NE(sink.warnings()[0].message.find("material \"velvet\" ("), std::string::npos) << sink.texts()[0];
    EXPECT_NE(sink.warnings()[0].message.find("Ps (sheen) is not supported"), std::string::npos) << sink.texts()[0];
}

}  // namespace
}  // namespace versor
