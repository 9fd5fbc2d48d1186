// Grouping channels into sets and choosing the sets two images are compared over.
#include "renderer/compare/channel_set.h"

#include <gtest/gtest.h>

namespace versor {
namespace {

Image withChannels(std::vector<std::string> names) { return Image(2, 2, std::move(names)); }

const Image kRender = withChannels(
    {"A", "B", "G", "R", "Z", "albedo.B", "albedo.G", "albedo.R", "variance.B", "variance.G", "variance.R"});

TEST(ChannelSet, GroupsColourLayersAndLoneChannels) {
    const std::vector<ChannelSet> sets = channelSets(kRender);
    ASSERT_EQ(sets.size(), 5u);
    EXPECT_EQ(sets[0], (ChannelSet{"rgb", {"R", "G", "B"}}));  // first, in R, G, B order
    EXPECT_EQ(sets[1], (ChannelSet{"A", {"A"}}));
    EXPECT_EQ(sets[2], (ChannelSet{"Z", {"Z"}}));
    EXPECT_EQ(sets[3], (ChannelSet{"albedo", {"albedo.B", "albedo.G", "albedo.R"}}));
    EXPECT_EQ(sets[4].name, "variance");
}

TEST(ChannelSet, DefaultIsEverySharedSetButVariance) {
    const Image plain = withChannels({"R", "G", "B", "A"});
    const std::vector<ChannelSet> chosen = selectChannelSets(plain, "t.exr", kRender, "r.exr", {});
    ASSERT_EQ(chosen.size(), 2u);
    EXPECT_EQ(chosen[0].name, "rgb");
    EXPECT_EQ(chosen[1].name, "A");
    EXPECT_EQ(setsNotIn(kRender, chosen), (std::vector<std::string>{"Z", "albedo"}));
}

TEST(ChannelSet, RequestedSetsComeInTheOrderAsked) {
    const std::vector<std::string> asked{"albedo", "rgb"};
    const std::vector<ChannelSet> chosen = selectChannelSets(kRender, "t.exr", kRender, "r.exr", asked);
    ASSERT_EQ(chosen.size(), 2u);
    EXPECT_EQ(chosen[0].name, "albedo");
    EXPECT_EQ(chosen[1].name, "rgb");
}

TEST(ChannelSet, AMissingSetNamesTheFileAndTheSet) {
    const Image plain = withChannels({"R", "G", "B"});
    const std::vector<std::string> asked{"albedo"};
    try {
        selectChannelSets(plain, "test.exr", kRender, "ref.exr", asked);
        FAIL() << "no error";
    } catch (const ChannelMismatchError& e) {
        EXPECT_NE(std::string(e.what()).find("test.exr has no channel set \"albedo\""), std::string::npos) << e.what();
    }
    try {
        selectChannelSets(kRender, "test.exr", plain, "ref.exr", asked);
        FAIL() << "no error";
    } catch (const ChannelMismatchError& e) {
        EXPECT_NE(std::string(e.what()).find("the reference ref.exr has no channel set \"albedo\""), std::string::npos)
            << e.what();
    }
}

TEST(ChannelSet, ASetWithOtherChannelsIsAMismatch) {
    const Image twoAlbedo = withChannels({"R", "G", "B", "albedo.R", "albedo.G"});
    EXPECT_THROW(selectChannelSets(twoAlbedo, "t.exr", kRender, "r.exr", {}), ChannelMismatchError);
    EXPECT_THROW(selectChannelSets(withChannels({"Y"}), "t.exr", kRender, "r.exr", {}), ChannelMismatchError);
}

}  // namespace
}  // namespace versor
