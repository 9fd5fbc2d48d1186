// Output path patterns: '#' runs and printf placeholders padded exactly like printf's %0Nd
// (checked against snprintf), literal folders, every validation error with its caret, file-name
// matching for leftover listing, and the default placeholder for a multi-frame render.
#include "renderer/sequence/output_pattern.h"

#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "renderer/core/error.h"
#include "tests/unit/sequence/sequence_test_support.h"

namespace versor {
namespace {

using test::firstLine;
using test::sequenceErrorOf;

constexpr std::int32_t kMin = std::numeric_limits<std::int32_t>::min();
constexpr std::int32_t kMax = std::numeric_limits<std::int32_t>::max();

std::string path(const std::string& pattern, std::int32_t frame) {
    return OutputPattern::parse(pattern).framePath(frame);
}

// The first line of the message OutputPattern::parse(text) throws.
std::string parseError(const std::string& text) {
    return firstLine(sequenceErrorOf([&] { OutputPattern::parse(text); }).what());
}

std::string printfFrame(int width, std::int32_t frame) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%0*d", width, int(frame));
    return buffer;
}

TEST(OutputPattern, HashRunIsTheZeroPaddedFrameNumber) {
    EXPECT_EQ(path("shot.####.exr", 7), "shot.0007.exr");
    EXPECT_EQ(path("shot.####.exr", 0), "shot.0000.exr");
    EXPECT_EQ(path("shot.####.exr", 9999), "shot.9999.exr");
    EXPECT_EQ(path("f#.exr", 7), "f7.exr");
    EXPECT_EQ(path("####", 42), "0042");
    EXPECT_EQ(OutputPattern::parse("shot.####.exr").frameWidth(), 4);
}

TEST(OutputPattern, WideFrameNumbersAreNeverTruncated) {
    EXPECT_EQ(path("shot.####.exr", 12345), "shot.12345.exr");
    EXPECT_EQ(path("shot.#.exr", kMax), "shot.2147483647.exr");
}

TEST(OutputPattern, NegativeFramesPadLikePrintfWithTheSignInTheWidth) {
    EXPECT_EQ(path("shot.####.exr", -7), "shot.-007.exr");
    EXPECT_EQ(path("shot.####.exr", -1234), "shot.-1234.exr");
    EXPECT_EQ(path("shot.%04d.exr", -7), "shot.-007.exr");
    EXPECT_EQ(path("shot.%d.exr", -7), "shot.-7.exr");
    EXPECT_EQ(path("shot.####.exr", kMin), "shot.-2147483648.exr");
}

TEST(OutputPattern, HashesAndPrintfPlaceholdersMatchSnprintf) {
    const std::int32_t frames[] = {0, 1, -1, 7, -7, 99, -99, 1000, 12345, -12345, kMax, kMin, kMin + 1};
    for (int width = 1; width <= 12; ++width) {
        const OutputPattern hashes = OutputPattern::parse(fmt::format("f{}", std::string(std::size_t(width), '#')));
        const OutputPattern printf = OutputPattern::parse(fmt::format("f%0{}d", width));
        for (const std::int32_t frame : frames) {
            const std::string expected = fmt::format("f{}", printfFrame(width, frame));
            EXPECT_EQ(hashes.framePath(frame), expected) << width << " " << frame;
            EXPECT_EQ(printf.framePath(frame), expected) << width << " " << frame;
        }
    }
    EXPECT_EQ(path("f%d", -123), fmt::format("f{}", printfFrame(1, -123)));
}

TEST(OutputPattern, PrintfPlaceholders) {
    EXPECT_EQ(path("f_%d.exr", 7), "f_7.exr");
    EXPECT_EQ(path("f_%05d.exr", 7), "f_00007.exr");
    EXPECT_EQ(path("f_%032d.exr", 1), "f_" + std::string(31, '0') + "1.exr");
    EXPECT_EQ(OutputPattern::parse("f_%d.exr").frameWidth(), 1);
    EXPECT_EQ(OutputPattern::parse("f_%012d.exr").frameWidth(), 12);
}

TEST(OutputPattern, PercentPercentIsALiteralPercent) {
    EXPECT_EQ(path("100%%_%04d.exr", 7), "100%_0007.exr");
    EXPECT_EQ(path("100%%_####.exr", 7), "100%_0007.exr");
    const OutputPattern escaped = OutputPattern::parse("a%%d.exr");  // "%%" then "d": no placeholder
    EXPECT_FALSE(escaped.hasFramePlaceholder());
    EXPECT_EQ(escaped.framePath(3), "a%d.exr");
}

TEST(OutputPattern, WithoutPlaceholderEveryFrameHasTheSamePath) {
    const OutputPattern pattern = OutputPattern::parse("renders/out.exr");
    EXPECT_FALSE(pattern.hasFramePlaceholder());
    EXPECT_EQ(pattern.frameWidth(), 0);
    EXPECT_EQ(pattern.framePath(3), "renders/out.exr");
    EXPECT_EQ(pattern.framePath(-3), "renders/out.exr");
    EXPECT_EQ(pattern.text(), "renders/out.exr");
}

TEST(OutputPattern, FolderPartIsLiteral) {
    EXPECT_EQ(path("take#2/100%/shot.####.exr", 1), "take#2/100%/shot.0001.exr");
    EXPECT_EQ(path("a%%b/x.%d.exr", 5), "a%%b/x.5.exr");
    EXPECT_FALSE(OutputPattern::parse("renders/####/beauty.exr").hasFramePlaceholder());
    EXPECT_EQ(path("renders/####/beauty.exr", 3), "renders/####/beauty.exr");
    EXPECT_FALSE(OutputPattern::parse("/home/me/C#/out.exr").hasFramePlaceholder());
    // A folder that would be two placeholders, or a bad '%', is no error either.
    EXPECT_EQ(path("#%s#/f.#.exr", 2), "#%s#/f.2.exr");
}

TEST(OutputPattern, FolderIsThePartBeforeTheLastSlash) {
    EXPECT_EQ(OutputPattern::parse("renders/shot.####.exr").folder(), "renders");
    EXPECT_EQ(OutputPattern::parse("a/b/shot.exr").folder(), "a/b");
    EXPECT_EQ(OutputPattern::parse("a//b//shot.exr").folder(), "a//b");
    EXPECT_EQ(OutputPattern::parse("/shot.exr").folder(), "/");
    EXPECT_EQ(OutputPattern::parse("shot.exr").folder(), "");
    EXPECT_EQ(OutputPattern::parse("take#2/f.#.exr").folder(), "take#2");
}

TEST(OutputPattern, EmptyPatternIsAnError) {
    EXPECT_EQ(parseError(""),
              "output pattern \"\": the pattern is empty: expected a file path such as "
              "\"renders/shot.####.exr\"");
}

TEST(OutputPattern, PatternWithoutAFileNameIsAnError) {
    EXPECT_EQ(parseError("renders/"),
              "output pattern \"renders/\": expected a file name after the last \"/\", found nothing at column 9");
    EXPECT_EQ(parseError("renders/.."),
              "output pattern \"renders/..\": expected a file name after the last \"/\", found \"..\", a folder, at "
              "column 9");
    EXPECT_EQ(parseError("."),
              "output pattern \".\": expected a file name after the last \"/\", found \".\", a folder, "
              "at column 1");
}

TEST(OutputPattern, SecondPlaceholderIsAnErrorPointingAtIt) {
    const SequenceError error = sequenceErrorOf([] { OutputPattern::parse("shot.##.%04d.exr", "--output"); });
    EXPECT_STREQ(error.what(),
                 "--output \"shot.##.%04d.exr\": expected at most one frame placeholder, found \"##\" at column 6 and "
                 "\"%04d\" at column 9\n"
                 "    shot.##.%04d.exr\n"
                 "            ^");
    EXPECT_EQ(error.column(), 9u);
    EXPECT_EQ(
        parseError("a#b#.exr"),
        "output pattern \"a#b#.exr\": expected at most one frame placeholder, found \"#\" at column 2 and \"#\" at "
        "column 4");
    EXPECT_EQ(
        parseError("%d_%d"),
        "output pattern \"%d_%d\": expected at most one frame placeholder, found \"%d\" at column 1 and \"%d\" at "
        "column 4");
}

TEST(OutputPattern, OtherPercentSequencesAreAnError) {
    EXPECT_EQ(parseError("shot.%s.exr"),
              "output pattern \"shot.%s.exr\": expected \"%d\", \"%0Nd\" or \"%%\", found "
              "\"%s\" at column 6 (write \"%%\" for a literal \"%\")");
    EXPECT_EQ(parseError("shot.%5d.exr"),
              "output pattern \"shot.%5d.exr\": expected \"%d\", \"%0Nd\" or \"%%\", found "
              "\"%5d\" at column 6 (frame numbers are padded with zeros only: \"%05d\")");
    EXPECT_EQ(parseError("shot.%"),
              "output pattern \"shot.%\": expected \"%d\", \"%0Nd\" or \"%%\", found \"%\" at "
              "column 6 (write \"%%\" for a literal \"%\")");
    EXPECT_EQ(parseError("shot.%-04d.exr"),
              "output pattern \"shot.%-04d.exr\": expected \"%d\", \"%0Nd\" or \"%%\", "
              "found \"%-04d\" at column 6 (write \"%%\" for a literal \"%\")");
    EXPECT_NE(parseError("shot.%0d.exr").find("found \"%0d\" at column 6"), std::string::npos);
    EXPECT_NE(parseError("shot.%004d.exr").find("found \"%004d\" at column 6"), std::string::npos);
    EXPECT_NE(parseError("shot.%04x.exr").find("found \"%04x\" at column 6"), std::string::npos);
    EXPECT_NE(parseError("100%.exr").find("found \"%.e\" at column 4"), std::string::npos);
}

TEST(OutputPattern, PlaceholderWiderThanThirtyTwoIsAnError) {
    EXPECT_EQ(parseError("shot.%040d.exr"),
              "output pattern \"shot.%040d.exr\": the width of \"%040d\" at column 6 must be from 1 to 32, found 40");
    EXPECT_NE(parseError("f%099999999999999999999d").find("must be from 1 to 32, found 99999999999999999999"),
              std::string::npos);
    EXPECT_EQ(parseError("f" + std::string(33, '#')),
              "output pattern \"f" + std::string(33, '#') +
                  "\": a run of 33 \"#\" at column 2 asks for more than the 32 digits allowed");
    EXPECT_EQ(OutputPattern::parse("f" + std::string(32, '#')).frameWidth(), 32);
}

TEST(OutputPattern, NulCharacterIsAnError) {
    const std::string text("a\0b.exr", 7);
    EXPECT_EQ(parseError(text),
              "output pattern \"a\\x00b.exr\": a path cannot contain a NUL character, found one at column 2");
}

TEST(OutputPattern, ColumnsCountCharactersNotBytes) {
    // "été/" is 4 characters in 6 bytes; the '%' is the 10th character.
    const SequenceError error = sequenceErrorOf([] { OutputPattern::parse("été/shot.%s.exr"); });
    EXPECT_EQ(error.column(), 10u);
    const std::string message = error.what();
    EXPECT_NE(message.find("found \"%s\" at column 10"), std::string::npos) << message;
    EXPECT_TRUE(message.ends_with("\n    été/shot.%s.exr\n             ^")) << message;
}

TEST(OutputPattern, MatchesExactlyTheFileNamesItProduces) {
    const OutputPattern pattern = OutputPattern::parse("renders/shot.####.exr");
    EXPECT_TRUE(pattern.matchesFileName("shot.0007.exr"));
    EXPECT_TRUE(pattern.matchesFileName("shot.12345.exr"));
    EXPECT_TRUE(pattern.matchesFileName("shot.-007.exr"));
    EXPECT_TRUE(pattern.matchesFileName("shot.-2147483648.exr"));
    EXPECT_FALSE(pattern.matchesFileName("shot.007.exr"));
    EXPECT_FALSE(pattern.matchesFileName("shot.00012345.exr"));
    EXPECT_FALSE(pattern.matchesFileName("shot.+007.exr"));
    EXPECT_FALSE(pattern.matchesFileName("shot.-000.exr"));
    EXPECT_FALSE(pattern.matchesFileName("shot.2147483648.exr"));
    EXPECT_FALSE(pattern.matchesFileName("shot..exr"));
    EXPECT_FALSE(pattern.matchesFileName("shot.0007.png"));
    EXPECT_FALSE(pattern.matchesFileName("renders/shot.0007.exr"));
    const OutputPattern plain = OutputPattern::parse("f_%d.exr");
    EXPECT_TRUE(plain.matchesFileName("f_7.exr"));
    EXPECT_FALSE(plain.matchesFileName("f_07.exr"));
    const OutputPattern still = OutputPattern::parse("out/100%%.exr");
    EXPECT_TRUE(still.matchesFileName("100%.exr"));
    EXPECT_FALSE(still.matchesFileName("100%%.exr"));
}

TEST(OutputPattern, MatchesEveryFrameItFormats) {
    std::mt19937 random(7);
    std::uniform_int_distribution<std::int32_t> anyFrame(kMin, kMax);
    std::uniform_int_distribution<int> anyWidth(1, 12);
    for (int trial = 0; trial < 500; ++trial) {
        const int width = anyWidth(random);
        const OutputPattern pattern = OutputPattern::parse("dir/s_" + std::string(std::size_t(width), '#') + "_v2.exr");
        const std::int32_t frame = trial % 2 == 0 ? anyFrame(random) : anyFrame(random) % 1000;
        const std::string name = pattern.framePath(frame).substr(4);
        EXPECT_TRUE(pattern.matchesFileName(name)) << name;
    }
}

TEST(OutputPattern, DefaultPlaceholderGoesBeforeTheExtension) {
    EXPECT_EQ(withDefaultFramePlaceholder("renders/shot.exr"), "renders/shot.####.exr");
    EXPECT_EQ(withDefaultFramePlaceholder("shot"), "shot.####");
    EXPECT_EQ(withDefaultFramePlaceholder(".hidden"), ".hidden.####");
    EXPECT_EQ(withDefaultFramePlaceholder("renders.v2/shot"), "renders.v2/shot.####");
    EXPECT_EQ(withDefaultFramePlaceholder("a/b.tar.gz"), "a/b.tar.####.gz");
    EXPECT_EQ(withDefaultFramePlaceholder("shot.exr", 6), "shot.######.exr");
    EXPECT_EQ(withDefaultFramePlaceholder("take#2/shot.exr"), "take#2/shot.####.exr");
    const std::string escaped = withDefaultFramePlaceholder("100%%.exr");
    EXPECT_EQ(escaped, "100%%.####.exr");
    EXPECT_EQ(OutputPattern::parse(escaped).framePath(1), "100%.0001.exr");
}

TEST(OutputPattern, DefaultPlaceholderLeavesAPatternWithOneAlone) {
    EXPECT_EQ(withDefaultFramePlaceholder("shot.%04d.exr"), "shot.%04d.exr");
    EXPECT_EQ(withDefaultFramePlaceholder("shot_#.exr", 6), "shot_#.exr");
}

TEST(OutputPattern, DefaultPlaceholderRejectsBadInput) {
    EXPECT_NE(firstLine(sequenceErrorOf([] { withDefaultFramePlaceholder("shot.%s.exr", 4, "--output"); }).what())
                  .find("--output \"shot.%s.exr\": expected"),
              std::string::npos);
    for (const int digits : {0, 33}) {
        try {
            withDefaultFramePlaceholder("shot.exr", digits);
            ADD_FAILURE() << "expected an Error for " << digits << " digits";
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find("digits must be from 1 to 32, found " + std::to_string(digits)),
                      std::string::npos);
        }
    }
}

}  // namespace
}  // namespace versor
