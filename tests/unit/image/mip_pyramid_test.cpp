#include "renderer/image/mip_pyramid.h"

#include <gtest/gtest.h>

namespace versor {
namespace {

// A width x height level whose red channel is value(i, j), the others 0.
template <typename Value>
MipLevel levelOf(int width, int height, Value value) {
    MipLevel level{width, height, {}};
    for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i) level.texels.push_back({float(value(i, j)), 0.0f, 0.0f, 1.0f});
    return level;
}

double meanRed(const MipLevel& level) {
    double sum = 0;
    for (const Rgba& t : level.texels) sum += t.r;
    return sum / double(level.texels.size());
}

TEST(MipPyramid, PowerOfTwoLevelsAverageTwoByTwoBlocks) {
    const std::vector<MipLevel> levels = buildMipPyramid(levelOf(4, 2, [](int i, int j) { return 10 * j + i; }));
    ASSERT_EQ(levels.size(), 3u);  // 4 x 2, 2 x 1, 1 x 1
    EXPECT_EQ(levels[1].width, 2);
    EXPECT_EQ(levels[1].height, 1);
    EXPECT_EQ(levels[1].texel(0, 0).r, 5.5f);  // (0 + 1 + 10 + 11) / 4
    EXPECT_EQ(levels[1].texel(1, 0).r, 7.5f);  // (2 + 3 + 12 + 13) / 4
    EXPECT_EQ(levels[2].width, 1);
    EXPECT_EQ(levels[2].texel(0, 0).r, 6.5f);
    EXPECT_EQ(levels[2].texel(0, 0).a, 1.0f);
}

TEST(MipPyramid, OddSizesAverageTheAreaEachTexelCovers) {
    // A row of 5 halves to 2 texels of 2.5 source texels each: the middle one is split.
    const std::vector<MipLevel> levels = buildMipPyramid(levelOf(5, 1, [](int i, int) { return i; }));
    ASSERT_EQ(levels.size(), 3u);                    // 5, 2, 1
    EXPECT_FLOAT_EQ(levels[1].texel(0, 0).r, 0.8f);  // (0 + 1 + 0.5 * 2) / 2.5
    EXPECT_FLOAT_EQ(levels[1].texel(1, 0).r, 3.2f);  // (0.5 * 2 + 3 + 4) / 2.5
    EXPECT_FLOAT_EQ(levels[2].texel(0, 0).r, 2.0f);
}

TEST(MipPyramid, EveryLevelKeepsTheMeanOfANonPowerOfTwoImage) {
    const std::vector<MipLevel> levels =
        buildMipPyramid(levelOf(7, 3, [](int i, int j) { return (i * 7 + j * 13) % 5; }));
    ASSERT_EQ(levels.size(), 3u);  // 7 x 3, 3 x 1, 1 x 1
    EXPECT_EQ(levels[1].width, 3);
    EXPECT_EQ(levels[1].height, 1);
    EXPECT_EQ(levels[2].width, 1);
    for (const MipLevel& level : levels) EXPECT_NEAR(meanRed(level), meanRed(levels[0]), 1e-6) << level.width;
}

TEST(MipPyramid, OneTexelIsItsOwnPyramid) {
    const std::vector<MipLevel> levels = buildMipPyramid(levelOf(1, 1, [](int, int) { return 3; }));
    ASSERT_EQ(levels.size(), 1u);
    EXPECT_EQ(levels[0].texel(0, 0).r, 3.0f);
}

}  // namespace
}  // namespace versor
