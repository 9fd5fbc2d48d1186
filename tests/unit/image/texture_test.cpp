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

// The centre of texel (column i, row j from the top), in uv with v up.
Vec2f centre(int i, int j) { return {(float(i) + 0.5f) / 4.0f, 1.0f - (float(j) + 0.5f) / 2.0f}; }

TEST(Texture, BilinearAtTexelCentresGivesTheTexels) {
    const Texture texture(numberedImage());
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 4; ++i) {
            const Rgb c = texture.lookup(centre(i, j));
            EXPECT_EQ(c, Rgb(float(10 * j + i), 1.0f, float(j))) << i << ", " << j;
        }
}

TEST(Texture, BilinearInterpolatesBetweenCentres) {
    const Texture texture(numberedImage());
    // Halfway between columns 1 and 2 of the top row: (1 + 2) / 2.
    EXPECT_EQ(texture.lookup({0.5f, 0.75f}).x, 1.5f);
    // A quarter of the way from column 0 to 1 and halfway down from row 0 to row 1 (v = 0.5):
    // (0.75 * 0 + 0.25 * 1) * 0.5 + (0.75 * 10 + 0.25 * 11) * 0.5 = 5.25
    EXPECT_EQ(texture.lookup({0.1875f, 0.5f}).x, 5.25f);
}

TEST(Texture, VEqualToOneIsTheTopRowOfTheImage) {
    const Texture nearest(numberedImage(), TextureFilter::Nearest);
    EXPECT_EQ(nearest.lookup({0.1f, 0.99f}).x, 0.0f);   // top-left texel, row 0
    EXPECT_EQ(nearest.lookup({0.1f, 0.01f}).x, 10.0f);  // bottom-left texel, row 1
    EXPECT_EQ(nearest.lookup({0.9f, 0.01f}).x, 13.0f);
}

TEST(Texture, RepeatsOutsideTheUnitSquare) {
    const Texture texture(numberedImage());
    const Vec2f inside = centre(1, 0);
    EXPECT_EQ(texture.lookup({inside.x + 3.0f, inside.y - 2.0f}), texture.lookup(inside));
    EXPECT_EQ(texture.lookup({inside.x - 1.0f, inside.y + 1.0f}), texture.lookup(inside));
    // u = 0 lies between the last and the first column, which are neighbours when repeating.
    EXPECT_EQ(texture.lookup({0.0f, 0.75f}).x, 1.5f);  // (3 + 0) / 2
    EXPECT_EQ(texture.lookup({1.0f, 0.75f}).x, 1.5f);
    // v = 1 lies between the top row and the bottom one: (0 + 10) / 2 in column 0.
    EXPECT_EQ(texture.lookup({0.125f, 1.0f}).x, 5.0f);
    EXPECT_EQ(texture.lookup({0.125f, 0.0f}).x, 5.0f);
}

TEST(Texture, NearestPicksTheTexelContainingThePoint) {
    const Texture texture(numberedImage(), TextureFilter::Nearest);
    EXPECT_EQ(texture.lookup({0.26f, 0.74f}).x, 1.0f);
    EXPECT_EQ(texture.lookup({0.24f, 0.74f}).x, 0.0f);
    EXPECT_EQ(texture.lookup({0.0f, 0.0f}).x, 10.0f);    // bottom-left corner
    EXPECT_EQ(texture.lookup({-0.01f, 0.74f}).x, 3.0f);  // wraps to the last column
}

TEST(Texture, NonFiniteCoordinatesGiveATexelNotNan) {
    const Texture texture(numberedImage());
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const Rgb c = texture.lookup({nan, std::numeric_limits<float>::infinity()});
    EXPECT_TRUE(isFinite(c));
    EXPECT_EQ(c, texture.lookup({0.0f, 0.0f}));
}

TEST(Texture, GreyImageIsReplicatedAndColourlessImageRefused) {
    Image grey(1, 1, {"Y"});
    grey.at(0, 0, 0) = 0.25f;
    EXPECT_EQ(Texture(grey).lookup({0.5f, 0.5f}), Rgb(0.25f, 0.25f, 0.25f));
    EXPECT_THROW(Texture(Image(1, 1, {"Z", "A"})), Error);
    EXPECT_THROW(Texture{Image()}, Error);
}

}  // namespace
}  // namespace versor
