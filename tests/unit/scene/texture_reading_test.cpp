// Textures as scene materials name them: the file shared, decoded as its use says, and the
// wrap mode, filter and transform of each use; every bad value located.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <fstream>
#include <string>
#include <variant>

#include "renderer/core/warnings.h"
#include "renderer/image/exr_writer.h"
#include "renderer/image/png_writer.h"
#include "renderer/image/srgb.h"
#include "renderer/scene/scene_loader.h"
#include "tests/unit/image/temp_dir.h"
#include "tests/unit/scene/scene_test_support.h"

namespace versor {
namespace {

using test::sceneErrorOf;

class TextureReading : public ::testing::Test {
protected:
    // grey.png: 2 x 1, both texels code 128 in R, G and B.
    void SetUp() override {
        const std::array<std::uint8_t, 6> codes{128, 128, 128, 128, 128, 128};
        writePng(m_dir.file("grey.png"), 2, 1, 3, codes);
    }

    // A scene whose materials are `materials` (an object's inside), with no objects.
    Scene load(const std::string& materials) const {
        return loadSceneFromString(R"({"camera": {}, "materials": {)" + materials + R"(}, "objects": []})", "t.json",
                                   m_dir.path().string());
    }
    SceneError loadError(const std::string& materials) const {
        return sceneErrorOf([&] { load(materials); });
    }
    static const TextureMap& albedoMap(const Scene& scene, std::size_t material) {
        return std::get<DiffuseMaterial>(scene.materials[material].model).albedoTexture.value();
    }

    test::TempDir m_dir;
};

TEST_F(TextureReading, AColourMapIsDecodedFromSrgbAndSharedBetweenItsUses) {
    const Scene scene = load(R"("a": {"type": "diffuse", "albedo_texture": "grey.png"},
                                "b": {"type": "diffuse", "albedo_texture": {"file": "grey.png", "wrap": "mirror"}},
                                "c": {"type": "principled", "base_color_texture": "grey.png"})");
    const TextureMap& a = albedoMap(scene, 0);
    const TextureMap& b = albedoMap(scene, 1);
    EXPECT_EQ(a.texture, b.texture) << "one file, one texture";
    EXPECT_EQ(std::get<PrincipledMaterial>(scene.materials[2].model).baseColorTexture.value().texture, a.texture);
    EXPECT_EQ(a.sampling.wrapU, TextureWrap::Repeat);
    EXPECT_EQ(a.sampling.wrapV, TextureWrap::Repeat);
    EXPECT_EQ(b.sampling.wrapU, TextureWrap::Mirror);
    EXPECT_EQ(b.sampling.wrapV, TextureWrap::Mirror);
    EXPECT_EQ(a.texture->lookup({0.5f, 0.5f}).r, float(srgbToLinear(128.0 / 255.0)));
    EXPECT_EQ(std::ranges::count_if(scene.inputFiles, [](const std::string& f) { return f.ends_with("grey.png"); }), 1);
}

TEST_F(TextureReading, AFloatColourMapIsLinearAlready) {
    Image half(1, 1, {"R", "G", "B"});
    half.at(0, 0, 0) = half.at(0, 0, 1) = half.at(0, 0, 2) = 0.5f;
    writeExr(m_dir.file("half.exr"), half);
    const Scene scene = load(R"("a": {"type": "diffuse", "albedo_texture": "half.exr"})");
    EXPECT_EQ(albedoMap(scene, 0).texture->lookup({0.5f, 0.5f}).r, 0.5f);
}

TEST_F(TextureReading, AnMtlsMapAndASceneMaterialNamingOneFileShareIt) {
    std::ofstream(m_dir.file("tri.obj")) << "mtllib tri.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
                                            "usemtl paint\nf 1/1 2/2 3/3\n";
    std::ofstream(m_dir.file("tri.mtl")) << "newmtl paint\nKd 1 1 1\nmap_Kd grey.png\n";
    const Scene scene = loadSceneFromString(
        R"({"camera": {}, "materials": {"a": {"type": "diffuse", "albedo_texture": "grey.png"}},
            "objects": [{"mesh": "tri.obj"}]})",
        "t.json", m_dir.path().string());
    ASSERT_EQ(scene.materials.size(), 2u);
    EXPECT_EQ(albedoMap(scene, 0).texture, albedoMap(scene, 1).texture);
}

TEST_F(TextureReading, AnMtlsScaleOffsetAndClampOptionsApplyInObjsTextureSpace) {
    std::ofstream(m_dir.file("tri.obj")) << "mtllib tri.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
                                            "usemtl paint\nf 1/1 2/2 3/3\n";
    std::ofstream(m_dir.file("tri.mtl"))
        << "newmtl paint\nKd 1 1 1\nmap_Kd -s 2 3 1 -o 0.25 0.5 0 -clamp on grey.png\n";
    const Scene scene =
        loadSceneFromString(R"({"camera": {}, "objects": [{"mesh": "tri.obj"}]})", "t.json", m_dir.path().string());
    const TextureMap& map = albedoMap(scene, 0);
    EXPECT_EQ(map.sampling.wrapU, TextureWrap::Clamp);
    EXPECT_EQ(map.sampling.wrapV, TextureWrap::Clamp);
    // MTL's uv' = s uv + o, with v up as OBJ's texture coordinates have it.
    const Vec2f moved = map.transform.apply({0.125f, 0.25f});
    EXPECT_FLOAT_EQ(moved.x, 2 * 0.125f + 0.25f);
    EXPECT_FLOAT_EQ(moved.y, 3 * 0.25f + 0.5f);
}

// The PBR extension's maps and numbers, d and map_d, and rough glass map onto the principled
// material (scenes/README.md); a greyscale map_Bump is a height map, said and left out.
TEST_F(TextureReading, AnMtlsPbrMapsAndNumbersBecomeThePrincipledMaterials) {
    const std::array<std::uint8_t, 3> bluish{128, 128, 255};
    writePng(m_dir.file("normal.png"), 1, 1, 3, bluish);
    std::ofstream(m_dir.file("m.obj")) << "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
                                          "usemtl maps\nf 1/1 2/2 3/3\nusemtl cutout\nf 1/1 2/2 3/3\n"
                                          "usemtl frosted\nf 1/1 2/2 3/3\nusemtl embossed\nf 1/1 2/2 3/3\n"
                                          "usemtl sign\nf 1/1 2/2 3/3\n";
    std::ofstream(m_dir.file("m.mtl"))
        << "newmtl maps\nKd 0.5 0.5 0.5\nmap_Pr grey.png\nPm 0.5\nmap_Pm grey.png\nPc 0.75\nPcr 0.25\n"
           "map_Bump -bm 0.5 normal.png\n"
           "newmtl cutout\nKd 0.2 0.6 0.2\nd 0.5\nmap_d grey.png\n"
           "newmtl frosted\nKd 0 0 0\nillum 4\nNi 1.45\nPr 0.3\n"
           "newmtl embossed\nKd 0.5 0.5 0.5\nmap_Bump grey.png\n"
           "newmtl sign\nKd 0.1 0.1 0.1\nmap_Ke grey.png\n";
    CollectingWarningSink sink;
    const ScopedWarningSink scope(sink);
    const Scene scene =
        loadSceneFromString(R"({"camera": {}, "objects": [{"mesh": "m.obj"}]})", "t.json", m_dir.path().string());
    const auto slot = [&](const std::string& name) -> const PrincipledMaterial& {
        const auto& names = scene.meshes.at(0).mesh.materialSlotNames;
        const std::size_t i = std::size_t(std::find(names.begin(), names.end(), name) - names.begin());
        return std::get<PrincipledMaterial>(scene.materials.at(scene.objects.at(0).slotMaterials.at(i)).model);
    };
    const PrincipledMaterial& maps = slot("maps");
    ASSERT_TRUE(maps.roughnessTexture && maps.metallicTexture && maps.normalMap);
    EXPECT_EQ(maps.parameters.roughness, 1.0f) << "map_Pr without Pr: the map's values as they are";
    EXPECT_EQ(maps.parameters.metallic, 0.5f) << "Pm beside map_Pm is its factor";
    EXPECT_EQ(maps.parameters.clearcoat, 0.75f);
    EXPECT_EQ(maps.parameters.clearcoatRoughness, 0.25f);
    EXPECT_EQ(maps.normalMap->scale, 0.5f) << "map_Bump's -bm";
    EXPECT_EQ(maps.roughnessTexture->texture->lookup({0.5f, 0.5f}).r, 128.0f / 255.0f) << "data maps stay linear";
    const PrincipledMaterial& cutout = slot("cutout");
    EXPECT_EQ(cutout.coverage.alphaMode, AlphaMode::Blend);
    EXPECT_EQ(cutout.coverage.alpha, 0.5f);
    EXPECT_TRUE(cutout.coverage.alphaTexture.has_value());
    const PrincipledMaterial& frosted = slot("frosted");
    EXPECT_EQ(frosted.parameters.transmission, 1.0f);
    EXPECT_EQ(frosted.parameters.roughness, 0.3f);
    EXPECT_EQ(frosted.parameters.ior, 1.45f);
    EXPECT_EQ(frosted.parameters.baseColor, (Rgb{1, 1, 1})) << "clear glass: Kd 0 is no tint";
    EXPECT_FALSE(slot("embossed").normalMap.has_value());
    const PrincipledMaterial& sign = slot("sign");
    ASSERT_TRUE(sign.emission && sign.emissionTexture);
    EXPECT_EQ(sign.emission->radiance, (Rgb{1, 1, 1})) << "map_Ke alone: Ke is white beside it";
    ASSERT_EQ(sink.warnings().size(), 1u);
    EXPECT_NE(sink.texts()[0].find("material \"embossed\""), std::string::npos) << sink.texts()[0];
    EXPECT_NE(sink.texts()[0].find("greyscale, a height map"), std::string::npos) << sink.texts()[0];
}

TEST_F(TextureReading, ReadsTheWrapFilterAndTransformOfEachUse) {
    const Scene scene = load(R"("a": {"type": "diffuse", "albedo_texture": {"file": "grey.png", "wrap": "clamp",
                                      "filter": "nearest", "offset": [0.5, 0.25], "rotation": 90, "scale": [2, 3]}},
                                "b": {"type": "diffuse", "albedo_texture": {"file": "grey.png", "scale": 2,
                                      "wrap": ["mirror", "clamp"]}})");
    const TextureMap& a = albedoMap(scene, 0);
    EXPECT_EQ(a.sampling.wrapU, TextureWrap::Clamp);
    EXPECT_EQ(a.sampling.wrapV, TextureWrap::Clamp);
    EXPECT_EQ(a.sampling.filter, TextureFilter::Nearest);
    const TextureTransform expected({0.5, 0.25}, 90.0, {2, 3});
    EXPECT_EQ(a.transform.apply({0.1f, 0.7f}), expected.apply({0.1f, 0.7f}));
    EXPECT_FALSE(a.transform.isIdentity());
    const TextureMap& b = albedoMap(scene, 1);
    EXPECT_EQ(b.sampling.filter, TextureFilter::Trilinear);
    EXPECT_EQ(b.sampling.wrapU, TextureWrap::Mirror);
    EXPECT_EQ(b.sampling.wrapV, TextureWrap::Clamp);
    EXPECT_EQ(b.transform.apply({0.25f, 1.0f}), (Vec2f{0.5f, 1.0f}));  // one number scales both axes
    EXPECT_TRUE(albedoMap(load(R"("a": {"type": "diffuse", "albedo_texture": "grey.png"})"), 0).transform.isIdentity());
}

// glTF's metallicRoughnessTexture is data: read linear, its factors (metallic, roughness)
// defaulting to glTF's 1 so the texture's values are used as they are.
TEST_F(TextureReading, AMetallicRoughnessMapIsLinearAndItsFactorsDefaultToOne) {
    const Scene scene = load(R"("a": {"type": "principled", "metallic_roughness_texture": "grey.png"},
                                "b": {"type": "principled", "metallic_roughness_texture": "grey.png",
                                      "metallic": 0.5, "roughness": 0.25})");
    const auto& a = std::get<PrincipledMaterial>(scene.materials[0].model);
    ASSERT_TRUE(a.metallicRoughnessTexture);
    EXPECT_EQ(a.metallicRoughnessTexture->texture->lookup({0.5f, 0.5f}).g, 128.0f / 255.0f) << "not sRGB-decoded";
    EXPECT_EQ(a.parameters.metallic, 1.0f);
    EXPECT_EQ(a.parameters.roughness, 1.0f);
    const auto& b = std::get<PrincipledMaterial>(scene.materials[1].model);
    EXPECT_EQ(b.parameters.metallic, 0.5f);
    EXPECT_EQ(b.parameters.roughness, 0.25f);
    EXPECT_FALSE(hasUniformBsdf(scene.materials[0])) << "the texture varies the BSDF";
}

// The emission texture is colour (sRGB-decoded) and multiplies emission x emission_strength,
// whose colour defaults to white beside a texture; a black factor emits nothing.
TEST_F(TextureReading, AnEmissionMapIsSrgbAndMultipliesTheEmission) {
    const Scene scene = load(R"("a": {"type": "principled", "emission_texture": "grey.png", "emission_strength": 3},
                                "b": {"type": "principled", "emission_texture": "grey.png", "emission": [0, 0, 0]})");
    const Material& a = scene.materials[0];
    ASSERT_NE(a.emissive(), nullptr);
    EXPECT_EQ(a.emissive()->radiance, (Rgb{3, 3, 3}));
    ASSERT_NE(a.emissionTexture(), nullptr);
    EXPECT_EQ(a.emissionTexture()->texture->lookup({0.5f, 0.5f}).r, float(srgbToLinear(128.0 / 255.0)));
    EXPECT_TRUE(hasUniformBsdf(a)) << "emission is not part of the BSDF";
    EXPECT_EQ(scene.materials[1].emissive(), nullptr);
    EXPECT_EQ(scene.materials[1].emissionTexture(), nullptr);
}

TEST_F(TextureReading, BadPrincipledMapsAreLocated) {
    SceneError e = loadError(R"("m": {"type": "principled", "metallic_roughness_texture": 1})");
    EXPECT_EQ(e.pointer(), "/materials/m/metallic_roughness_texture");
    e = loadError(R"("m": {"type": "principled", "emission_texture": {"file": "missing.png"}})");
    EXPECT_EQ(e.pointer(), "/materials/m/emission_texture/file");
    EXPECT_NE(e.message().find("missing.png"), std::string::npos) << e.what();
    e = loadError(R"("m": {"type": "principled", "emission_texture": "missing.png", "emission": [0, 0, 0]})");
    EXPECT_EQ(e.pointer(), "/materials/m/emission_texture") << "read even where nothing emits";
    e = loadError(
        R"("m": {"type": "principled", "metallic_roughness_texture": "grey.png", "roughness_texture": "grey.png"})");
    EXPECT_EQ(e.pointer(), "/materials/m/roughness_texture");
    EXPECT_NE(e.message().find("not both"), std::string::npos) << e.what();
}

TEST_F(TextureReading, BadValuesAreLocated) {
    const auto errorAt = [&](const std::string& texture) {
        return loadError(R"("m": {"type": "diffuse", "albedo_texture": )" + texture + "}");
    };
    SceneError e = errorAt(R"({"file": "grey.png", "wrap": "wrap"})");
    EXPECT_EQ(e.pointer(), "/materials/m/albedo_texture/wrap");
    EXPECT_NE(e.message().find("\"mirror\""), std::string::npos) << e.what();
    e = errorAt(R"({"file": "grey.png", "wrap": ["clamp", "wrap"]})");
    EXPECT_EQ(e.pointer(), "/materials/m/albedo_texture/wrap/1");
    e = errorAt(R"({"file": "grey.png", "wrap": ["clamp"]})");
    EXPECT_EQ(e.pointer(), "/materials/m/albedo_texture/wrap");
    EXPECT_NE(e.message().find("along v"), std::string::npos) << e.what();
    e = errorAt(R"({"file": "grey.png", "filter": "cubic"})");
    EXPECT_EQ(e.pointer(), "/materials/m/albedo_texture/filter");
    e = errorAt(R"({"file": "grey.png", "offset": [1, 2, 3]})");
    EXPECT_EQ(e.pointer(), "/materials/m/albedo_texture/offset");
    EXPECT_NE(e.message().find("2 numbers"), std::string::npos) << e.what();
    e = errorAt(R"({"file": "grey.png", "scale": [1]})");
    EXPECT_EQ(e.pointer(), "/materials/m/albedo_texture/scale");
    e = errorAt(R"({"file": "grey.png", "rotation": [90]})");
    EXPECT_EQ(e.pointer(), "/materials/m/albedo_texture/rotation");
    e = errorAt(R"({"wrap": "clamp"})");
    EXPECT_EQ(e.pointer(), "/materials/m/albedo_texture");
    EXPECT_NE(e.message().find("file"), std::string::npos) << e.what();
    e = errorAt(R"({"file": "grey.png", "wrap_s": "clamp"})");
    EXPECT_NE(e.message().find("wrap_s"), std::string::npos) << e.what();
    e = errorAt("3");
    EXPECT_EQ(e.pointer(), "/materials/m/albedo_texture");
    e = errorAt(R"({"file": "missing.png"})");
    EXPECT_EQ(e.pointer(), "/materials/m/albedo_texture/file");
    EXPECT_NE(e.message().find("missing.png"), std::string::npos) << e.what();
}

}  // namespace
}  // namespace versor
