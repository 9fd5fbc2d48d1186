// Alpha modes and single-sided principled surfaces in whole renders: a mask texture cuts a
// leaf out of a plane for camera and shadow rays alike (a leaf-shaped shadow), blend lets a
// fraction alpha of the camera's and the light's rays through, deterministically at any thread
// count, and double_sided false lets every ray through a back face, camera and shadow rays
// alike.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string>

#include "renderer/image/png_writer.h"
#include "tests/unit/image/temp_dir.h"
#include "tests/unit/render/render_test_support.h"

namespace versor {
namespace {

using test::renderImage;

// The camera at z = 3 looks down -z at the origin (fov 40: its view is 2.18 wide at z = 0 and
// 2.91 wide at z = -1), 16 x 16 pixels; a directional light travels along [1, 0, -1].
std::string sceneJson(const std::string& sheetMaterial, const std::string& sheetRotation, double sheetScale, bool floor,
                      int spp = 16) {
    return R"({
      "camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "fov": 40},
      "film": {"resolution": [16, 16], "spp": )" +
           std::to_string(spp) + R"(},
      "render": {"max_depth": 0, "seed": 3},
      "materials": {"sheet": )" +
           sheetMaterial + R"(, "floor": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]}},
      "objects": [
        {"shape": "rectangle", "material": "sheet", "scale": )" +
           std::to_string(sheetScale) + R"(, "rotation": {"axis": [1, 0, 0], "angle": )" + sheetRotation + R"(}})" +
           (floor ? R"(,
        {"shape": "rectangle", "material": "floor", "scale": 8, "translation": [0, 0, -1],
         "rotation": {"axis": [1, 0, 0], "angle": 90}})"
                  : "") +
           R"(],
      "lights": [{"type": "directional", "direction": [1, 0, -1], "irradiance": [1, 1, 1]}]
    })";
}

float pixel(const Image& image, int x, int y, const char* channel) {
    return image.at(x, y, image.channelIndex(channel));
}

// A sheet facing +z (towards the camera), 1 wide.
constexpr const char* kFacingCamera = "90";
// A sheet facing -z (away from the camera).
constexpr const char* kFacingAway = "-90";

class AlphaRender : public ::testing::Test {
protected:
    // leaf.png: 8 x 8 white texels, alpha 0 on the left half (u < 0.5), 255 on the right.
    void SetUp() override {
        std::array<std::uint8_t, 8 * 8 * 4> texels{};
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 8; ++x) {
                std::uint8_t* t = &texels[std::size_t(4 * (8 * y + x))];
                t[0] = t[1] = t[2] = 255;
                t[3] = x < 4 ? 0 : 255;
            }
        writePng(m_dir.file("leaf.png"), 8, 8, 4, texels);
    }
    Scene load(const std::string& json) const { return loadSceneFromString(json, "t.json", m_dir.path().string()); }

    test::TempDir m_dir;
};

TEST_F(AlphaRender, AMaskTextureCutsTheSheetForTheCamera) {
    // The sheet fills the view; u grows with world x, so the left half of the image is cut away
    // and shows the (black) background, alpha 0; the right half is the sheet.
    const Image image = renderImage(load(sceneJson(
        R"({"type": "principled", "base_color_texture": "leaf.png", "alpha_mode": "mask"})", kFacingCamera, 4, false)));
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) EXPECT_EQ(pixel(image, x, y, "A"), x < 8 ? 0.0f : 1.0f) << x << ", " << y;
    // An opaque material ignores the texture's alpha.
    const Image opaque = renderImage(
        load(sceneJson(R"({"type": "principled", "base_color_texture": "leaf.png"})", kFacingCamera, 4, false)));
    EXPECT_EQ(pixel(opaque, 2, 8, "A"), 1.0f);
}

TEST_F(AlphaRender, AMaskLeafCastsALeafShapedShadow) {
    // The sheet is 1 wide; the light, slanting along +x, casts its shadow 1 further along x on
    // the floor at z = -1. Pixel column 12 sees the floor at x in [0.73, 0.91], whose shadow
    // rays cross the sheet's cut-away half; column 14 sees x in [1.09, 1.27], whose shadow rays
    // cross its opaque half. Direct light only, so a shadow is exactly black.
    const std::string leaf = R"({"type": "principled", "base_color_texture": "leaf.png", "alpha_mode": "mask"})";
    const Image masked = renderImage(load(sceneJson(leaf, kFacingCamera, 1, true)));
    const Image opaque = renderImage(
        load(sceneJson(R"({"type": "principled", "base_color_texture": "leaf.png"})", kFacingCamera, 1, true)));
    for (int y = 7; y <= 8; ++y) {
        EXPECT_GT(pixel(masked, 12, y, "R"), 0.05f) << "lit through the cut-out";
        EXPECT_EQ(pixel(masked, 14, y, "R"), 0.0f) << "in the leaf's shadow";
        EXPECT_EQ(pixel(opaque, 12, y, "R"), 0.0f) << "an opaque sheet shadows it";
        EXPECT_EQ(pixel(opaque, 14, y, "R"), 0.0f);
    }
}

TEST_F(AlphaRender, AConstantAlphaBelowTheCutoffHidesTheSheet) {
    const Image hidden =
        renderImage(load(sceneJson(R"({"type": "principled", "alpha_mode": "mask", "alpha": 0.5, "alpha_cutoff": 0.6})",
                                   kFacingCamera, 4, false)));
    const Image shown =
        renderImage(load(sceneJson(R"({"type": "principled", "alpha_mode": "mask", "alpha": 0.5, "alpha_cutoff": 0.5})",
                                   kFacingCamera, 4, false)));
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            EXPECT_EQ(pixel(hidden, x, y, "A"), 0.0f);
            EXPECT_EQ(pixel(shown, x, y, "A"), 1.0f);
        }
}

// The mean of `channel` over the pixels of columns x0..x1, rows y0..y1.
double meanOver(const Image& image, const char* channel, int x0, int x1, int y0, int y1) {
    double sum = 0;
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) sum += pixel(image, x, y, channel);
    return sum / ((x1 - x0 + 1) * (y1 - y0 + 1));
}

TEST_F(AlphaRender, BlendLetsOneMinusAlphaOfTheCameraRaysThrough) {
    // The sheet fills the view: a quarter of the camera's samples stop on it.
    const Image image = renderImage(load(
        sceneJson(R"({"type": "principled", "alpha_mode": "blend", "alpha": 0.25})", kFacingCamera, 4, false, 64)));
    // 16384 samples: the fraction's standard deviation is 0.0034.
    EXPECT_NEAR(meanOver(image, "A", 0, 15, 0, 15), 0.25, 0.02);
}

TEST_F(AlphaRender, BlendLetsOneMinusAlphaOfTheShadowRaysThrough) {
    // Columns 14 and 15 see floor in the sheet's shadow (as in the mask test, the whole sheet
    // opaque now): three quarters of the light gets through.
    const auto floorLight = [&](const char* alpha) {
        const Image image = renderImage(
            load(sceneJson(std::string(R"({"type": "principled", "alpha_mode": "blend", "alpha": )") + alpha + "}",
                           kFacingCamera, 1, true, 256)));
        return meanOver(image, "R", 14, 15, 6, 9);
    };
    const double unshadowed = floorLight("0");
    ASSERT_GT(unshadowed, 0.05);
    // 2048 shadow rays: the fraction's standard deviation is 0.0096.
    EXPECT_NEAR(floorLight("0.25") / unshadowed, 0.75, 0.05);
    EXPECT_EQ(floorLight("1"), 0.0);
}

TEST_F(AlphaRender, BlendIsTheSameToTheBitAtAnyThreadCount) {
    const Scene scene = load(
        sceneJson(R"({"type": "principled", "alpha_mode": "blend", "alpha": 0.5, "base_color_texture": "leaf.png"})",
                  kFacingCamera, 1, true));
    EXPECT_EQ(renderImage(scene, 1), renderImage(scene, 2));
}

TEST_F(AlphaRender, ASingleSidedSheetLetsEveryRayThroughItsBackFace) {
    const std::string singleSided = R"({"type": "principled", "double_sided": false})";
    // Facing away, the camera sees its back: gone, column 8 shows the floor as lit as column 2
    // beside the sheet (floor whose shadow rays miss it). Its front faces the floor and meets the
    // shadow rays, so the floor in its shadow (columns 12 and 14) is dark.
    const Image away = renderImage(load(sceneJson(singleSided, kFacingAway, 1, true)));
    EXPECT_EQ(pixel(away, 8, 8, "R"), pixel(away, 2, 8, "R")) << "the camera sees the lit floor through it";
    EXPECT_GT(pixel(away, 8, 8, "R"), 0.05f);
    EXPECT_EQ(pixel(away, 12, 8, "R"), 0.0f);
    EXPECT_EQ(pixel(away, 14, 8, "R"), 0.0f);
    // Facing the camera, it is seen, and the shadow rays meet its back face and pass.
    const Image facing = renderImage(load(sceneJson(singleSided, kFacingCamera, 1, true)));
    EXPECT_GT(pixel(facing, 14, 8, "R"), 0.05f);
    // Two-sided (the default), it is seen and shadows from both sides.
    const Image twoSided = renderImage(load(sceneJson(R"({"type": "principled"})", kFacingAway, 1, true)));
    EXPECT_EQ(pixel(twoSided, 14, 8, "R"), 0.0f);
    EXPECT_NE(pixel(twoSided, 8, 8, "R"), pixel(twoSided, 2, 8, "R"));
}

}  // namespace
}  // namespace versor
