// The message of SequenceError: quoted text, caret under the right character (counted in UTF-8
// characters), a window for long texts, no excerpt where it would mislead.
#include "renderer/sequence/sequence_error.h"

#include <string>

#include <gtest/gtest.h>

namespace versor {
namespace {

TEST(SequenceError, MessageQuotesTheTextAndPutsACaretUnderTheColumn) {
    const SequenceError error("--frames", "1-20x0", 6, "a step must be a positive integer, found \"0\" at column 6");
    EXPECT_STREQ(error.what(),
                 "--frames \"1-20x0\": a step must be a positive integer, found \"0\" at column 6\n"
                 "    1-20x0\n"
                 "         ^");
}

TEST(SequenceError, CaretMaySitOnePastTheEnd) {
    const SequenceError error("--frames", "5-", 3, "found nothing");
    EXPECT_STREQ(error.what(), "--frames \"5-\": found nothing\n    5-\n      ^");
}

TEST(SequenceError, IsAVersorError) {
    try {
        throw SequenceError("o", "t", 1, "r");
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "o \"t\": r\n    t\n    ^");
    }
}

TEST(SequenceError, NoColumnMeansNoExcerpt) {
    EXPECT_STREQ(SequenceError("--frames", "0-300", 0, "frame 0 is outside").what(),
                 "--frames \"0-300\": frame 0 is outside");
    EXPECT_STREQ(SequenceError("--frame", "", 0, "frame 3 is outside").what(), "--frame: frame 3 is outside");
    EXPECT_STREQ(SequenceError("--frames", "", 1, "the list is empty").what(), "--frames \"\": the list is empty");
}

TEST(SequenceError, CaretCountsCharactersNotBytes) {
    // "ü" is two bytes; the caret goes under the fourth character, "x".
    const SequenceError error("p", "aüdx", 4, "r");
    EXPECT_STREQ(error.what(), "p \"aüdx\": r\n    aüdx\n       ^");
}

TEST(SequenceError, LongTextIsShownAsAWindowAroundTheCaret) {
    std::string text;
    for (int i = 1; i <= 60; ++i) text += std::to_string(i) + ",";
    text += "oops";  // column 172
    const std::size_t column = text.size() - 3;
    const std::string message = SequenceError("--frames", text, column, "r").what();
    const std::string excerpt = message.substr(message.find('\n'));
    // 40 characters before the caret, after "..." that says the start was cut.
    const std::string window = "..." + text.substr(column - 1 - 40);
    EXPECT_EQ(excerpt, "\n    " + window + "\n    " + std::string(43, ' ') + "^");
}

TEST(SequenceError, ControlCharactersAreEscapedAndSuppressTheExcerpt) {
    const SequenceError error("--frames", "1\n2", 2, "r");
    EXPECT_STREQ(error.what(), "--frames \"1\\n2\": r");
}

TEST(SequenceError, QuotedEscapesQuotesBackslashesAndControls) {
    EXPECT_EQ(quoted("a\"b\\c"), "\"a\\\"b\\\\c\"");
    EXPECT_EQ(quoted("\t\r\x01\x7f"), "\"\\t\\r\\x01\\x7F\"");
    EXPECT_EQ(quoted("été"), "\"été\"");
}

TEST(SequenceError, ColumnAtCountsCodePoints) {
    EXPECT_EQ(columnAt("abc", 0), 1u);
    EXPECT_EQ(columnAt("abc", 3), 4u);
    EXPECT_EQ(columnAt("été/x", 5), 4u);  // byte 5 is "/", after three characters in five bytes
    EXPECT_EQ(columnAt("ab", 99), 3u);
}

}  // namespace
}  // namespace versor
