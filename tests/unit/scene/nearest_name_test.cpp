// Typo suggestions: edit distance and the closeness rule.
#include "renderer/scene/nearest_name.h"

#include <gtest/gtest.h>

#include <array>
#include <string>
#include <vector>

namespace versor {
namespace {

constexpr std::array<std::string_view, 4> kCameraKeys = {"position", "look_at", "up", "fov"};

TEST(NearestName, EditDistanceCountsEachKindOfEditOnce) {
    EXPECT_EQ(editDistance("", ""), 0u);
    EXPECT_EQ(editDistance("abc", ""), 3u);
    EXPECT_EQ(editDistance("", "abc"), 3u);
    EXPECT_EQ(editDistance("postion", "position"), 1u);    // insertion
    EXPECT_EQ(editDistance("positionn", "position"), 1u);  // deletion
    EXPECT_EQ(editDistance("posotion", "position"), 1u);   // substitution
    EXPECT_EQ(editDistance("psoition", "position"), 1u);   // adjacent transposition
    EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
    EXPECT_EQ(editDistance("ca", "abc"), 3u);  // optimal string alignment: no edit of a transposed pair
}

TEST(NearestName, EditDistanceIsSymmetric) {
    const std::vector<std::string> words = {"look_at", "lookat", "loko_at", "up", "fov", "", "orientation"};
    for (const std::string& a : words) {
        for (const std::string& b : words) EXPECT_EQ(editDistance(a, b), editDistance(b, a)) << a << " " << b;
    }
}

TEST(NearestName, SuggestsAPlausibleTypo) {
    EXPECT_EQ(nearestName("postion", kCameraKeys), "position");
    EXPECT_EQ(nearestName("lookat", kCameraKeys), "look_at");
    EXPECT_EQ(nearestName("Position", kCameraKeys), "position");  // case is ignored
    EXPECT_EQ(nearestName("fvo", kCameraKeys), "fov");
}

TEST(NearestName, SuggestsNothingWhenNothingIsClose) {
    EXPECT_FALSE(nearestName("colour", kCameraKeys).has_value());
    EXPECT_FALSE(nearestName("at", kCameraKeys).has_value());  // "up" is 2 edits away: too many for 2 letters
    EXPECT_FALSE(nearestName("x", std::array<std::string_view, 1>{"y"}).has_value());  // never a whole-name swap
    EXPECT_FALSE(nearestName("anything", std::span<const std::string_view>()).has_value());
}

TEST(NearestName, TiesGoToTheEarlierCandidate) {
    constexpr std::array<std::string_view, 2> candidates = {"cat", "car"};
    EXPECT_EQ(nearestName("caz", candidates), "cat");
}

TEST(NearestName, HintSuggestsOrLists) {
    EXPECT_EQ(nameHint("flor", std::array<std::string_view, 2>{"wall", "floor"}), "did you mean \"floor\"?");
    EXPECT_EQ(nameHint("glass", std::array<std::string_view, 2>{"wall", "floor"}),
              "expected one of \"wall\", \"floor\"");
    EXPECT_EQ(nameHint("glass", std::span<const std::string_view>()), "");
}

TEST(NearestName, QuotedListIsCapped) {
    constexpr std::array<std::string_view, 4> names = {"a", "b", "c", "d"};
    EXPECT_EQ(quotedList(names), "\"a\", \"b\", \"c\", \"d\"");
    EXPECT_EQ(quotedList(names, 2), "\"a\", \"b\", ... (2 more)");
}

}  // namespace
}  // namespace versor
