// The principled material's texture maps in whole renders: glTF's metallic-roughness packing read
// the right way round, an emission texture seen directly and as a light, and normal maps: a
// tilted map shades as a tilted plane, with +y along increasing v, and a mirrored-uv mesh keeps
// each half's handedness.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include "renderer/image/png_writer.h"
#include "renderer/image/srgb.h"
#include "tests/unit/image/temp_dir.h"
#include "tests/unit/render/render_test_support.h"
#include "tests/unit/scene/scene_test_support.h"

namespace versor {
namespace {

using test::expectCoveredPixelsNear;
using test::renderImage;

class PrincipledMapsRender : public ::testing::Test {
protected:
    // A 1 x 1 PNG of the given 8-bit codes.
    void writeTexel(const std::string& name, std::uint8_t r, std::uint8_t g, std::uint8_t b) const {
        const std::array<std::uint8_t, 3> codes{r, g, b};
        writePng(m_dir.file(name), 1, 1, 3, codes);
    }
    Scene load(const std::string& json) const { return loadSceneFromString(json, "t.json", m_dir.path().string()); }

    // A sphere of material `material` (a JSON object) lit by an environment and a point light,
    // so that both the roughness and the metallic parameter show.
    Scene sphere(const std::string& material) const {
        return load(R"({
          "camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "fov": 40},
          "film": {"resolution": [12, 12], "spp": 4},
          "materials": {"m": )" +
                    material + R"(},
          "objects": [{"shape": "sphere", "material": "m"}],
          "lights": [{"type": "point", "position": [2, 2, 3], "intensity": [20, 20, 20]}],
          "environment": {"color": [0.3, 0.4, 0.5]}
        })");
    }

    void writeFile(const std::string& name, const std::string& text) const { std::ofstream(m_dir.file(name)) << text; }

    test::TempDir m_dir;
};

// A square in the xz plane facing +y, x and z in [-2, 2], u = (x + 2) / 4 and v = (z + 2) / 4,
// every vertex normal `normal`.
std::string squareObj(const Vec3f& normal) {
    return fmt::format(R"(v -2 0 -2
v -2 0 2
v 2 0 2
v 2 0 -2
vt 0 0
vt 0 1
vt 1 1
vt 1 0
vn {:.9g} {:.9g} {:.9g}
f 1/1/1 2/2/1 3/3/1
f 1/1/1 3/3/1 4/4/1
)",
                       normal.x, normal.y, normal.z);
}

// The square seen from above, lit by a point light and the environment, with the normal AOV;
// steeply enough that the tilts below never bend (normal_mapping.h).
std::string squareScene(const std::string& mesh, const std::string& material) {
    return R"({
      "camera": {"position": [0, 4, 0.5], "look_at": [0, 0, 0], "fov": 30},
      "film": {"resolution": [12, 12], "spp": 4},
      "output": {"aovs": ["normal"]},
      "materials": {"m": )" +
           material + R"(},
      "objects": [{"mesh": ")" +
           mesh + R"(", "material": "m"}],
      "lights": [{"type": "point", "position": [1, 2, 1], "intensity": [10, 10, 10]}],
      "environment": {"color": [0.2, 0.2, 0.2]}
    })";
}

Vec3f normalAt(const Image& image, int x, int y) {
    return {image.at(x, y, image.channelIndex("normal.X")), image.at(x, y, image.channelIndex("normal.Y")),
            image.at(x, y, image.channelIndex("normal.Z"))};
}

// G is roughness and B metallic: a texel of G = 1, B = 0 gives the factors' roughness on a
// dielectric, and G = 0, B = 1 the factors' metal, mirror-smooth. Each renders bit for bit as the
// untextured material with those parameters, and the two differ (so a swap would show).
TEST_F(PrincipledMapsRender, MetallicRoughnessTextureReadsRoughnessFromGreenAndMetallicFromBlue) {
    writeTexel("rough_dielectric.png", 0, 255, 0);
    writeTexel("smooth_metal.png", 0, 0, 255);
    const std::string factors = R"("base_color": [0.9, 0.6, 0.2], "metallic": 0.8, "roughness": 0.4)";
    const Image roughDielectric = renderImage(
        sphere(R"({"type": "principled", "metallic_roughness_texture": "rough_dielectric.png", )" + factors + "}"));
    const Image smoothMetal = renderImage(
        sphere(R"({"type": "principled", "metallic_roughness_texture": "smooth_metal.png", )" + factors + "}"));
    const std::string base = R"({"type": "principled", "base_color": [0.9, 0.6, 0.2], )";
    EXPECT_TRUE(roughDielectric == renderImage(sphere(base + R"("metallic": 0, "roughness": 0.4})")));
    EXPECT_TRUE(smoothMetal == renderImage(sphere(base + R"("metallic": 0.8, "roughness": 0})")));
    EXPECT_FALSE(roughDielectric == smoothMetal);
}

// Separate roughness and metallic maps (Substance's, MTL's map_Pr and map_Pm) multiply their
// factors by their first channel: a red texel of 255 keeps the factor, 0 clears it.
TEST_F(PrincipledMapsRender, SeparateRoughnessAndMetallicMapsReadTheirFirstChannel) {
    writeTexel("full.png", 255, 0, 0);
    writeTexel("none.png", 0, 255, 255);
    const std::string base = R"({"type": "principled", "base_color": [0.9, 0.6, 0.2], )";
    const Image roughDielectric = renderImage(
        sphere(base + R"("roughness_texture": "full.png", "metallic_texture": "none.png", "roughness": 0.4})"));
    const Image smoothMetal = renderImage(
        sphere(base + R"("roughness_texture": "none.png", "metallic_texture": "full.png", "metallic": 0.8})"));
    EXPECT_TRUE(roughDielectric == renderImage(sphere(base + R"("metallic": 0, "roughness": 0.4})")));
    EXPECT_TRUE(smoothMetal == renderImage(sphere(base + R"("metallic": 0.8, "roughness": 0})")));
    EXPECT_FALSE(roughDielectric == smoothMetal);
}

// Seen directly, an emitter that reflects nothing shows its emission times the texel: 128 codes
// decoded from sRGB, times the factor and the strength.
TEST_F(PrincipledMapsRender, EmissionTextureMultipliesTheEmissionWhereThePathFindsIt) {
    writeTexel("glow.png", 128, 255, 0);
    const Image image = renderImage(load(R"({
      "camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "fov": 40},
      "film": {"resolution": [8, 8], "spp": 2},
      "output": {"aovs": ["variance"]},
      "materials": {"m": {"type": "principled", "base_color": [0, 0, 0], "specular": 0,
                          "emission": [1, 0.5, 1], "emission_strength": 2, "emission_texture": "glow.png"}},
      "objects": [{"shape": "sphere", "material": "m"}]
    })"));
    const float half = float(srgbToLinear(128.0 / 255.0));
    EXPECT_GT(expectCoveredPixelsNear(image, {2 * half, 1.0f, 0.0f}, 0.0), 20);
}

// A textured emitter lights the scene as an untextured one of the texel's radiance does: it is
// not a light for next-event estimation (an area light's radiance is uniform), so the paths'
// BSDF samples alone find it, unweighted, and the two images agree within their noise.
TEST_F(PrincipledMapsRender, ATexturedEmitterLightsTheSceneAsItsTexelsRadiance) {
    writeTexel("white.png", 255, 255, 255);
    const auto scene = [&](const std::string& emission) {
        return load(R"({
          "camera": {"position": [0, 0.5, 4], "look_at": [0, 0.3, 0], "fov": 40},
          "film": {"resolution": [8, 8], "spp": 64},
          "output": {"aovs": ["variance"]},
          "render": {"max_depth": 1, "seed": 3},
          "materials": {"floor": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]},
                        "lamp": {"type": "principled", "base_color": [0, 0, 0], "specular": 0, )" +
                    emission + R"(}},
          "objects": [{"shape": "rectangle", "scale": 4, "material": "floor"},
                      {"shape": "rectangle", "scale": 2, "translation": [0, 1, 0], "rotation": {"axis": [1, 0, 0], "angle": 180},
                       "material": "lamp"}]
        })");
    };
    // The lamp faces down (turned over) onto the floor; the camera looks in between.
    const Image plain = renderImage(scene(R"("emission": [1, 1, 1], "emission_strength": 2)"));
    const Image textured =
        renderImage(scene(R"("emission": [1, 1, 1], "emission_strength": 2, "emission_texture": "white.png")"));
    double plainSum = 0, texturedSum = 0, varianceSum = 0;
    const int r = plain.channelIndex("R"), vr = plain.channelIndex("variance.R");
    for (int y = 0; y < plain.height(); ++y)
        for (int x = 0; x < plain.width(); ++x) {
            plainSum += plain.at(x, y, r);
            texturedSum += textured.at(x, y, r);
            varianceSum += plain.at(x, y, vr) + textured.at(x, y, vr);
        }
    EXPECT_GT(plainSum, 1.0) << "the floor is lit";
    EXPECT_NEAR(texturedSum, plainSum, 5.0 * std::sqrt(varianceSum));
    EXPECT_FALSE(plain == textured) << "one is sampled by light sampling, the other not";
}

// A constant map tilting the normal by texel (170, 100, 230) shades the flat square as a square
// whose vertex normals are tilted so: x along the tangent (+x, increasing u) and y along
// increasing v (+z here), green below 0.5 tilting towards decreasing v. The normal AOVs agree to
// rounding and so do the radiances.
TEST_F(PrincipledMapsRender, AConstantNormalMapShadesAsATiltedPlane) {
    writeTexel("tilt.png", 170, 100, 230);
    const Vec3f ts{2.0f * 170 / 255 - 1, 2.0f * 100 / 255 - 1, 2.0f * 230 / 255 - 1};
    const Vec3f tilted = normalize(Vec3f{1, 0, 0} * ts.x + Vec3f{0, 0, 1} * ts.y + Vec3f{0, 1, 0} * ts.z);
    writeFile("flat.obj", squareObj({0, 1, 0}));
    writeFile("tilted.obj", squareObj(tilted));
    const std::string material = R"({"type": "principled", "base_color": [0.8, 0.8, 0.8], "roughness": 0.5)";
    const Image mapped = renderImage(load(squareScene("flat.obj", material + R"(, "normal_map": "tilt.png"})")));
    const Image reference = renderImage(load(squareScene("tilted.obj", material + "}")));
    const int r = mapped.channelIndex("R");
    double mappedSum = 0, referenceSum = 0;
    for (int y = 0; y < mapped.height(); ++y)
        for (int x = 0; x < mapped.width(); ++x) {
            const Vec3f n = normalAt(mapped, x, y), expected = normalAt(reference, x, y);
            ASSERT_NEAR(n.x, expected.x, 1e-4f) << x << ", " << y;
            ASSERT_NEAR(n.y, expected.y, 1e-4f) << x << ", " << y;
            ASSERT_NEAR(n.z, expected.z, 1e-4f) << x << ", " << y;
            EXPECT_NEAR(n.z, tilted.z, 1e-4f) << "tilted towards -z, decreasing v";
            mappedSum += mapped.at(x, y, r);
            referenceSum += reference.at(x, y, r);
        }
    EXPECT_LT(tilted.z, -0.2f);
    EXPECT_NEAR(mappedSum, referenceSum, 1e-3 * referenceSum);
    const Image flat = renderImage(load(squareScene("flat.obj", material + "}")));
    double flatSum = 0;
    for (int y = 0; y < flat.height(); ++y)
        for (int x = 0; x < flat.width(); ++x) flatSum += flat.at(x, y, r);
    EXPECT_GT(std::abs(flatSum - referenceSum), 0.05 * referenceSum) << "the tilt shows in the shading";
}

// Two halves of a square share the seam x = 0, the right one's u mirrored (u = 1 - |x| / 2): a map
// tilting towards +u turns the left half's normals to +x and the right half's to -x, and both
// halves' tilt along v (+z) is the same.
TEST_F(PrincipledMapsRender, AMirroredUvMeshKeepsEachHalfsHandedness) {
    writeTexel("tilt.png", 180, 150, 230);
    writeFile("mirrored.obj", R"(v -2 0 2
v 0 0 2
v 2 0 2
v -2 0 -2
v 0 0 -2
v 2 0 -2
vt 0 1
vt 1 1
vt 0 0
vt 1 0
vn 0 1 0
f 1/1/1 2/2/1 5/4/1
f 1/1/1 5/4/1 4/3/1
f 2/2/1 3/1/1 6/3/1
f 2/2/1 6/3/1 5/4/1
)");
    const Image image = renderImage(load(squareScene(
        "mirrored.obj",
        R"({"type": "principled", "base_color": [0.8, 0.8, 0.8], "normal_map": "tilt.png", "normal_scale": 1.5})")));
    const int w = image.width();
    for (int y = 2; y < image.height() - 2; ++y) {
        const Vec3f left = normalAt(image, 2, y), right = normalAt(image, w - 3, y);
        EXPECT_GT(left.x, 0.3f) << y;
        EXPECT_LT(right.x, -0.3f) << y;
        EXPECT_NEAR(left.z, right.z, 1e-4f) << y;
        EXPECT_NEAR(left.x, -right.x, 1e-4f) << y;
    }
}

// Mirrored by its transform (x -> -x), the square's tangent turns to -x in the world while
// increasing v stays +z: the handedness flips with the transform's determinant, so the mapped
// normal is the unmirrored one mirrored, not also turned along v.
TEST_F(PrincipledMapsRender, AMirroringTransformKeepsTheMapsHandedness) {
    writeTexel("tilt.png", 170, 100, 230);
    writeFile("flat.obj", squareObj({0, 1, 0}));
    std::string scene = squareScene("flat.obj", R"({"type": "principled", "normal_map": "tilt.png"})");
    const Image plain = renderImage(load(scene));
    scene.replace(scene.find(R"("material": "m"})"), 16, R"("material": "m", "scale": [-1, 1, 1]})");
    const Image mirrored = renderImage(load(scene));
    const Vec3f n = normalAt(plain, 6, 6), m = normalAt(mirrored, 6, 6);
    EXPECT_GT(n.x, 0.3f);
    EXPECT_NEAR(m.x, -n.x, 1e-5f);
    EXPECT_NEAR(m.y, n.y, 1e-5f);
    EXPECT_NEAR(m.z, n.z, 1e-5f);
    EXPECT_LT(m.z, -0.2f);
}

TEST_F(PrincipledMapsRender, ANormalMapOnAMeshWithoutTextureCoordinatesIsALocatedError) {
    writeTexel("tilt.png", 200, 90, 220);
    writeFile("bare.obj", "v 0 0 0\nv 1 0 0\nv 0 0 -1\nf 1 2 3\n");
    const SceneError error = test::sceneErrorOf(
        [&] { load(squareScene("bare.obj", R"({"type": "principled", "normal_map": "tilt.png"})")); });
    EXPECT_EQ(error.pointer(), "/objects/0");
    EXPECT_NE(error.message().find("texture coordinates"), std::string::npos) << error.what();
    EXPECT_NE(error.message().find("\"m\""), std::string::npos) << error.what();
    const SceneError scaleAlone =
        test::sceneErrorOf([&] { load(squareScene("bare.obj", R"({"type": "principled", "normal_scale": 2})")); });
    EXPECT_EQ(scaleAlone.pointer(), "/materials/m/normal_scale");
}

}  // namespace
}  // namespace versor
