#include "renderer/core/json_output.h"

#include <gtest/gtest.h>

namespace versor {
namespace {

// nlohmann's own dump() throws type_error.316 on the Latin-1 byte; a report must still be written.
TEST(JsonOutput, BytesThatAreNotUtf8BecomeTheReplacementCharacter) {
    const nlohmann::json report = {{"path", "caf\xE9.json"}};
    EXPECT_THROW(static_cast<void>(report.dump()), nlohmann::json::type_error);
    EXPECT_EQ(dumpJson(report), "{\"path\":\"caf\xEF\xBF\xBD.json\"}");
    EXPECT_EQ(dumpJson(nlohmann::ordered_json{{"b", 1}, {"a", "\xFF"}}, 1),
              "{\n \"b\": 1,\n \"a\": \"\xEF\xBF\xBD\"\n}");
    EXPECT_EQ(dumpJson(nlohmann::json("caf\xC3\xA9")), "\"caf\xC3\xA9\"");  // valid UTF-8 is kept as it is
}

TEST(JsonOutput, TellsUtf8FromOtherBytes) {
    EXPECT_TRUE(isValidUtf8("caf\xC3\xA9.obj"));
    EXPECT_TRUE(isValidUtf8(""));
    EXPECT_FALSE(isValidUtf8("caf\xE9.obj"));
    EXPECT_FALSE(isValidUtf8("\xC3"));  // cut short
}

}  // namespace
}  // namespace versor
