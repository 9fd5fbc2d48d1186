#include "renderer/image/texture.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "renderer/core/error.h"

namespace versor {
namespace {

// A 4 x 2 texture whose red channel numbers the texels: R = 10 * row + column, rows counted
// from the TOP of the image. Power-of-two sizes keep texel-centre coordinates exact in float.
Image numberedImage() {
    Image image(4, 2, {"R", "G", "B"});
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 4; ++x) {
            image.at(x, y, 0) = float(10 * y + x);
            image.at(x, y, 1) = 1.0f;
            image.at(x, y, 2) = float(y);
        }
    return image;
}

const TextureSampling kNearest{TextureWrap::Repeat, TextureWrap::Repeat, TextureFilter::Nearest};

// The centre of texel (column i, row j from the top), in uv with v up.
Vec2f centre(int i, int j) { return {(float(i) + 0.5f) / 4.0f, 1.0f - (float(j) + 0.5f) / 2.0f}; }

TEST(Texture, BilinearAtTexelCentresGivesTheTexels) {
    const Texture texture(numberedImage());
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 4; ++i) {
            const Rgb c = texture.lookupRgb(centre(i, j));
            EXPECT_EQ(c, Rgb(float(10 * j + i), 1.0f, float(j))) << i << ", " << j;
        }
}

TEST(Texture, BilinearInterpolatesBetweenCentres) {
    const Texture texture(numberedImage());
    // Halfway between columns 1 and 2 of the top row: (1 + 2) / 2.
    EXPECT_EQ(texture.lookup({0.5f, 0.75f}).r, 1.5f);
    // A quarter of the way from column 0 to 1 and halfway down from row 0 to row 1 (v = 0.5):
    // (0.75 * 0 + 0.25 * 1) * 0.5 + (0.75 * 10 + 0.25 * 11) * 0.5 = 5.25
    EXPECT_EQ(texture.lookup({0.1875f, 0.5f}).r, 5.25f);
}

TEST(Texture, VEqualToOneIsTheTopRowOfTheImage) {
    const Texture nearest(numberedImage());
    EXPECT_EQ(nearest.lookup({0.1f, 0.99f}, kNearest).r, 0.0f);   // top-left texel, row 0
    EXPECT_EQ(nearest.lookup({0.1f, 0.01f}, kNearest).r, 10.0f);  // bottom-left texel, row 1
    EXPECT_EQ(nearest.lookup({0.9f, 0.01f}, kNearest).r, 13.0f);
}

TEST(Texture, RepeatsOutsideTheUnitSquare) {
    const Texture texture(numberedImage());
    const Vec2f inside = centre(1, 0);
    EXPECT_EQ(texture.lookup({inside.x + 3.0f, inside.y - 2.0f}), texture.lookup(inside));
    EXPECT_EQ(texture.lookup({inside.x - 1.0f, inside.y + 1.0f}), texture.lookup(inside));
    // u = 0 lies between the last and the first column, which are neighbours when repeating.
    EXPECT_EQ(texture.lookup({0.0f, 0.75f}).r, 1.5f);  // (3 + 0) / 2
    EXPECT_EQ(texture.lookup({1.0f, 0.75f}).r, 1.5f);
    // v = 1 lies between the top row and the bottom one: (0 + 10) / 2 in column 0.
    EXPECT_EQ(texture.lookup({0.125f, 1.0f}).r, 5.0f);
    EXPECT_EQ(texture.lookup({0.125f, 0.0f}).r, 5.0f);
}

TEST(Texture, NearestPicksTheTexelContainingThePoint) {
    const Texture texture(numberedImage());
    EXPECT_EQ(texture.lookup({0.26f, 0.74f}, kNearest).r, 1.0f);
    EXPECT_EQ(texture.lookup({0.24f, 0.74f}, kNearest).r, 0.0f);
    EXPECT_EQ(texture.lookup({0.0f, 0.0f}, kNearest).r, 10.0f);    // bottom-left corner
    EXPECT_EQ(texture.lookup({-0.01f, 0.74f}, kNearest).r, 3.0f);  // wraps to the last column
}

TEST(Texture, NonFiniteCoordinatesGiveATexelNotNan) {
    const Texture texture(numberedImage());
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const Rgb c = texture.lookupRgb({nan, std::numeric_limits<float>::infinity()});
    EXPECT_TRUE(isFinite(c));
    EXPECT_EQ(c, texture.lookupRgb({0.0f, 0.0f}));
}

TEST(Texture, GreyImageIsReplicatedAndColourlessImageRefused) {
    Image grey(1, 1, {"Y"});
    grey.at(0, 0, 0) = 0.25f;
    EXPECT_EQ(Texture(grey).lookupRgb({0.5f, 0.5f}), Rgb(0.25f, 0.25f, 0.25f));
    EXPECT_THROW(Texture(Image(1, 1, {"Z", "A"})), Error);
    EXPECT_THROW(Texture{Image()}, Error);
}

TEST(Texture, KeepsAlphaAndGivesOneWithoutIt) {
    Image rgba(1, 1, {"R", "G", "B", "A"});
    rgba.at(0, 0, 0) = 0.1f;
    rgba.at(0, 0, 1) = 0.2f;
    rgba.at(0, 0, 2) = 0.3f;
    rgba.at(0, 0, 3) = 0.4f;
    const Rgba c = Texture(rgba).lookup({0.5f, 0.5f});
    EXPECT_EQ(c, (Rgba{0.1f, 0.2f, 0.3f, 0.4f}));
    EXPECT_EQ(c[1], 0.2f);  // one channel, as glTF's packed roughness (G) and metallic (B) read
    EXPECT_EQ(c[3], 0.4f);
    EXPECT_EQ(Texture(numberedImage()).lookup({0.5f, 0.5f}).a, 1.0f);
}

TEST(Texture, ClampExtendsTheEdgeTexels) {
    const Texture texture(numberedImage());
    const TextureSampling clamp{TextureWrap::Clamp, TextureWrap::Clamp, TextureFilter::Bilinear};
    // Left of the first column's centre the row reads column 0, not a blend with column 3.
    EXPECT_EQ(texture.lookup({0.0f, 0.75f}, clamp).r, 0.0f);
    EXPECT_EQ(texture.lookup({-5.0f, 0.75f}, clamp).r, 0.0f);
    EXPECT_EQ(texture.lookup({1.0f, 0.75f}, clamp).r, 3.0f);
    EXPECT_EQ(texture.lookup({1e30f, 0.75f}, clamp).r, 3.0f);
    EXPECT_EQ(texture.lookup({0.125f, 1.0f}, clamp).r, 0.0f);    // top row
    EXPECT_EQ(texture.lookup({0.125f, -3.0f}, clamp).r, 10.0f);  // bottom row
    const TextureSampling clampNearest{TextureWrap::Clamp, TextureWrap::Clamp, TextureFilter::Nearest};
    EXPECT_EQ(texture.lookup({-0.01f, 0.74f}, clampNearest).r, 0.0f);
    EXPECT_EQ(texture.lookup({1.3f, 0.74f}, clampNearest).r, 3.0f);
    // Each axis has its own mode: clamped along u, repeating along v (clamped, v = 2.26 would
    // read the top row and v = -0.26 the bottom one).
    const TextureSampling clampU{TextureWrap::Clamp, TextureWrap::Repeat, TextureFilter::Nearest};
    EXPECT_EQ(texture.lookup({-0.5f, 2.26f}, clampU).r, 10.0f);
    EXPECT_EQ(texture.lookup({1.5f, -0.26f}, clampU).r, 3.0f);
}

TEST(Texture, MirrorFlipsEveryOtherPeriod) {
    const Texture texture(numberedImage());
    const TextureSampling mirror{TextureWrap::Mirror, TextureWrap::Mirror, TextureFilter::Bilinear};
    const Vec2f inside = centre(1, 0);  // u = 0.375
    // u = 1.625 mirrors to 2 - 1.625 = 0.375; u = -0.375 to 0.375; u = 2.375 is a period on.
    EXPECT_EQ(texture.lookup({1.625f, inside.y}, mirror), texture.lookup(inside, mirror));
    EXPECT_EQ(texture.lookup({-0.375f, inside.y}, mirror), texture.lookup(inside, mirror));
    EXPECT_EQ(texture.lookup({2.375f, inside.y}, mirror), texture.lookup(inside, mirror));
    // At the seam u = 1 the edge meets its mirror image: column 3, unblended.
    EXPECT_EQ(texture.lookup({1.0f, 0.75f}, mirror).r, 3.0f);
    EXPECT_EQ(texture.lookup({0.0f, 0.75f}, mirror).r, 0.0f);
    const TextureSampling mirrorNearest{TextureWrap::Mirror, TextureWrap::Mirror, TextureFilter::Nearest};
    EXPECT_EQ(texture.lookup({1.1f, 0.74f}, mirrorNearest).r, 3.0f);  // 0.9: the last column
    EXPECT_EQ(texture.lookup({-0.1f, 0.74f}, mirrorNearest).r, 0.0f);
}

// A 4 x 4 checkerboard of single texels, 0 and 1: its level 1 is 0.5 everywhere.
Image checkerImage() {
    Image image(4, 4, {"R", "G", "B"});
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x)
            for (int c = 0; c < 3; ++c) image.at(x, y, c) = float((x + y) % 2);
    return image;
}

TEST(Texture, TrilinearReadsTheLevelAsWideAsTheFootprint) {
    const Texture texture(checkerImage());
    ASSERT_EQ(texture.levelCount(), 3);    // 4 x 4, 2 x 2, 1 x 1
    const Vec2f white = {0.375f, 0.875f};  // the centre of texel (1, 0)
    ASSERT_EQ(texture.lookup(white).r, 1.0f);
    // Up to one texel wide (1 / 4 in uv): the full-size image.
    EXPECT_EQ(texture.lookup(white, {}, 0.25f).r, 1.0f);
    // Two texels wide: level 1, all grey.
    EXPECT_EQ(texture.lookup(white, {}, 0.5f).r, 0.5f);
    // sqrt(2) texels: halfway between levels 0 and 1.
    EXPECT_NEAR(texture.lookup(white, {}, 0.25f * std::sqrt(2.0f)).r, 0.75f, 1e-6f);
    // Wider than the texture: its average.
    EXPECT_EQ(texture.lookup(white, {}, 100.0f).r, 0.5f);
    // A footprint that is not a number reads the full-size image.
    EXPECT_EQ(texture.lookup(white, {}, std::numeric_limits<float>::quiet_NaN()).r, 1.0f);
    // Bilinear and nearest ignore the footprint.
    EXPECT_EQ(texture.lookup(white, {TextureWrap::Repeat, TextureWrap::Repeat, TextureFilter::Bilinear}, 100.0f).r,
              1.0f);
    EXPECT_EQ(texture.lookup(white, kNearest, 100.0f).r, 1.0f);
}

}  // namespace
}  // namespace versor
