#include "renderer/image/image.h"

#include <gtest/gtest.h>

#include "renderer/core/error.h"

namespace versor {
namespace {

TEST(Image, StartsZeroFilledWithTheGivenChannels) {
    const Image image(3, 2, {"R", "G", "B", "albedo.R"});
    EXPECT_EQ(image.width(), 3);
    EXPECT_EQ(image.height(), 2);
    EXPECT_EQ(image.channelCount(), 4);
    EXPECT_EQ(image.channelNames()[3], "albedo.R");
    ASSERT_EQ(image.data().size(), 3u * 2u * 4u);
    for (const float v : image.data()) EXPECT_EQ(v, 0.0f);
    EXPECT_FALSE(image.empty());
    EXPECT_TRUE(Image().empty());
}

TEST(Image, StoresChannelsInterleavedRowByRowFromTheTop) {
    Image image(3, 2, {"R", "G"});
    image.at(2, 1, 1) = 7.0f;
    image.at(1, 0, 0) = 5.0f;
    // ((y * width + x) * channels + c)
    EXPECT_EQ(image.data()[(1 * 3 + 2) * 2 + 1], 7.0f);
    EXPECT_EQ(image.data()[(0 * 3 + 1) * 2 + 0], 5.0f);
    EXPECT_EQ(image.pixel(2, 1)[1], 7.0f);
    EXPECT_EQ(image.pixel(2, 1).size(), 2u);
}

TEST(Image, RejectsEmptyOrRepeatedChannelNamesAndNegativeSizes) {
    EXPECT_THROW(Image(2, 2, {"R", "R"}), Error);
    EXPECT_THROW(Image(2, 2, {"R", ""}), Error);
    EXPECT_THROW(Image(-1, 2, {"R"}), Error);
    EXPECT_THROW(Image(1 << 30, 1 << 30, {"R", "G"}), Error);
}

TEST(Image, FindsChannelsByExactName) {
    const Image image(1, 1, {"R", "G", "B", "albedo.R"});
    EXPECT_EQ(image.findChannel("albedo.R"), 3);
    EXPECT_FALSE(image.findChannel("r").has_value());
    EXPECT_EQ(image.channelIndex("G"), 1);
    try {
        image.channelIndex("Z");
        FAIL() << "expected an Error";
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "image has no channel \"Z\" (channels: \"R\", \"G\", \"B\", \"albedo.R\")");
    }
}

TEST(Image, RgbChannelsFindsColourOrReplicatesGrey) {
    EXPECT_EQ(Image(1, 1, {"A", "B", "G", "R"}).rgbChannels(), (std::array<int, 3>{3, 2, 1}));
    EXPECT_EQ(Image(1, 1, {"Y", "A"}).rgbChannels(), (std::array<int, 3>{0, 0, 0}));
    EXPECT_EQ(Image(1, 1, {"mask"}).rgbChannels(), (std::array<int, 3>{0, 0, 0}));
    EXPECT_THROW(Image(1, 1, {"R", "G"}).rgbChannels(), Error);
}

}  // namespace
}  // namespace versor
