#include "renderer/image/texture_map.h"

#include <cmath>

#include <gtest/gtest.h>

namespace versor {
namespace {

void expectNear(const Vec2f& actual, const Vec2f& expected) {
    EXPECT_NEAR(actual.x, expected.x, 1e-6f);
    EXPECT_NEAR(actual.y, expected.y, 1e-6f);
}

TEST(TextureTransform, TheDefaultChangesNothing) {
    const TextureTransform identity;
    EXPECT_TRUE(identity.isIdentity());
    EXPECT_EQ(identity.apply({0.3f, -7.1f}), (Vec2f{0.3f, -7.1f}));
    EXPECT_TRUE(TextureTransform({0, 0}, 0.0, {1, 1}).isIdentity());
    EXPECT_EQ(identity.lengthScale(), 1.0f);
}

TEST(TextureTransform, OffsetAndScaleActInGltfSpaceWithVDown) {
    // glTF's offset moves the origin of its space, the image's top-left corner: +0.25 in v
    // is a quarter down the image, so Versor's v (up) goes down by a quarter.
    expectNear(TextureTransform({0.5, 0.25}, 0.0, {1, 1}).apply({0.1f, 0.6f}), {0.6f, 0.35f});
    // Scale about glTF's origin, the top-left: Versor's top edge (v = 1) stays put.
    const TextureTransform twice({0, 0}, 0.0, {2, 2});
    expectNear(twice.apply({0.25f, 1.0f}), {0.5f, 1.0f});
    expectNear(twice.apply({0.25f, 0.75f}), {0.5f, 0.5f});
    EXPECT_FLOAT_EQ(TextureTransform({0, 0}, 0.0, {2, 8}).lengthScale(), 4.0f);
    EXPECT_FLOAT_EQ(TextureTransform({0, 0}, 30.0, {-2, 8}).lengthScale(), 4.0f);
}

TEST(TextureTransform, TheExtensionsExampleReadsTheLowerLeftQuadrantTurnedClockwise) {
    // KHR_texture_transform's example: offset [0, 1], rotation pi/2, scale [0.5, 0.5] "utilizes
    // only the lower left quadrant of the source image, rotated clockwise 90 degrees".
    const TextureTransform t({0, 1}, 90.0, {0.5, 0.5});
    // The unit square lands on [0, 0.5]^2, the lower-left quadrant (v up)...
    expectNear(t.apply({0, 0}), {0.5f, 0.0f});
    expectNear(t.apply({1, 0}), {0.5f, 0.5f});
    expectNear(t.apply({1, 1}), {0.0f, 0.5f});
    expectNear(t.apply({0, 1}), {0.0f, 0.0f});
    // ...and the surface's +u reads the image's +v (its up): the image turned clockwise.
    const Vec2f alongU = t.apply({0.6f, 0.5f}) - t.apply({0.4f, 0.5f});
    EXPECT_NEAR(alongU.x, 0.0f, 1e-6f);
    EXPECT_GT(alongU.y, 0.0f);
}

TEST(TextureMap, LooksUpThroughItsTransformAndSampling) {
    Image image(2, 1, {"R", "G", "B"});
    image.at(0, 0, 0) = 1.0f;  // left texel red, right texel black
    TextureMap map{
        std::make_shared<const Texture>(image), {TextureWrap::Clamp, TextureWrap::Clamp, TextureFilter::Nearest}, {}};
    EXPECT_EQ(map.lookup({{-3.0f, 0.5f}}).r, 1.0f);
    EXPECT_EQ(map.lookup({{3.0f, 0.5f}}).r, 0.0f);
    map.transform = TextureTransform({0.5, 0}, 0.0, {1, 1});  // reads half a width to the right
    EXPECT_EQ(map.lookup({{0.25f, 0.5f}}).r, 0.0f);
}

TEST(TextureMap, ScalesTheFootprintWithTheTransform) {
    // A 2 x 2 checkerboard: its 1 x 1 level is grey. A footprint of one texel (0.5) reads the
    // full-size image, but tiled 4 times it covers 2 texels: level 1.
    Image image(2, 2, {"R", "G", "B"});
    image.at(0, 0, 0) = image.at(1, 1, 0) = 1.0f;
    TextureMap map{std::make_shared<const Texture>(image), {}, {}};
    const Vec2f texelCentre{0.25f, 0.75f};
    EXPECT_EQ(map.lookup({texelCentre, 0.5f}).r, 1.0f);
    map.transform = TextureTransform({0, 0}, 0.0, {4, 1});
    EXPECT_EQ(map.lookup({{texelCentre.x / 4.0f, texelCentre.y}, 0.5f}).r, 0.5f);
}

}  // namespace
}  // namespace versor
