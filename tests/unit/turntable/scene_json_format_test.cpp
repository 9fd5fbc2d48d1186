#include <gtest/gtest.h>

#include "renderer/turntable/scene_json_format.h"

namespace versor {
namespace {

using Json = nlohmann::ordered_json;

TEST(SceneJsonFormat, ShortValuesStayOnOneLineLongOnesBreak) {
    const Json doc = {{"camera", {{"position", {0.1 + 0.2, -0.0, 1e-7}}, {"fov", 30}}},
                      {"objects", Json::array({{{"name", "a"}, {"scale", 2.5}}, {{"name", std::string(120, 'x')}}})}};
    const std::string text = formatSceneJson(doc);
    EXPECT_NE(text.find(R"("camera": { "position": [0.3, 0, 1e-07], "fov": 30 })"), std::string::npos) << text;
    EXPECT_NE(text.find("\n    { \"name\": \"a\", \"scale\": 2.5 },\n"), std::string::npos) << text;
    EXPECT_EQ(text.back(), '\n');
    EXPECT_EQ(Json::parse(text)["objects"][1]["name"], std::string(120, 'x'));
}

TEST(SceneJsonFormat, RoundTripsKeysOrderAndTwelveDigits) {
    const Json doc = {{"z", 1}, {"a", {{"b", 1.0 / 3.0}, {"s", "quote \" and \\"}}}, {"list", Json::array()}};
    const Json back = Json::parse(formatSceneJson(doc, 10));
    EXPECT_EQ(back.begin().key(), "z");
    EXPECT_EQ(back["a"]["b"].get<double>(), 0.333333333333);
    EXPECT_EQ(back["a"]["s"], "quote \" and \\");
    EXPECT_TRUE(back["list"].is_array());
}

}  // namespace
}  // namespace versor
