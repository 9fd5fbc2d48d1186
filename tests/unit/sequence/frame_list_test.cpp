// Frame lists: every form of the grammar, the order and duplicates of the result, the 32-bit
// and count limits, every error with the place it points at, and the compact text that reads
// back as the same list.
#include "renderer/sequence/frame_list.h"

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "renderer/sequence/sequence_error.h"
#include "tests/unit/sequence/sequence_test_support.h"

namespace versor {
namespace {

using test::firstLine;
using test::sequenceErrorOf;
using Frames = std::vector<std::int32_t>;

constexpr std::int32_t kMin = std::numeric_limits<std::int32_t>::min();
constexpr std::int32_t kMax = std::numeric_limits<std::int32_t>::max();

Frames range(std::int32_t first, std::int32_t last) {
    Frames frames;
    for (std::int64_t f = first; f <= last; ++f) frames.push_back(std::int32_t(f));
    return frames;
}

// The first line of the message parseFrameList(text) throws, with "--frames" as the origin.
std::string parseError(std::string_view text) {
    return firstLine(sequenceErrorOf([&] { parseFrameList(text, "--frames"); }).what());
}

TEST(FrameList, SingleFrame) {
    EXPECT_EQ(parseFrameList("12"), Frames{12});
    EXPECT_EQ(parseFrameList("0"), Frames{0});
}

TEST(FrameList, RangeIsInclusive) {
    EXPECT_EQ(parseFrameList("1-5"), range(1, 5));
    EXPECT_EQ(parseFrameList("7-7"), Frames{7});
}

TEST(FrameList, StepTakesEverySthFrameFromTheStartUpToTheEnd) {
    EXPECT_EQ(parseFrameList("1-10x3"), (Frames{1, 4, 7, 10}));
    EXPECT_EQ(parseFrameList("1-12x3"), (Frames{1, 4, 7, 10}));  // 12 is not on the step
    EXPECT_EQ(parseFrameList("5-6x10"), Frames{5});
    EXPECT_EQ(parseFrameList("3-9x1"), range(3, 9));
}

TEST(FrameList, CommaSeparatedItemsFromTheBrief) {
    const Frames frames = parseFrameList("1-240x2,300");
    ASSERT_EQ(frames.size(), 121u);
    EXPECT_EQ(frames[0], 1);
    EXPECT_EQ(frames[1], 3);
    EXPECT_EQ(frames[119], 239);
    EXPECT_EQ(frames[120], 300);
}

TEST(FrameList, NegativeFrames) {
    EXPECT_EQ(parseFrameList("-3"), Frames{-3});
    EXPECT_EQ(parseFrameList("-5--1"), range(-5, -1));
    EXPECT_EQ(parseFrameList("-2-2"), range(-2, 2));
    EXPECT_EQ(parseFrameList("-10-10x5"), (Frames{-10, -5, 0, 5, 10}));
    EXPECT_EQ(parseFrameList("-9--1x4"), (Frames{-9, -5, -1}));
}

TEST(FrameList, WhitespaceAroundItemsIsAllowed) {
    EXPECT_EQ(parseFrameList("  1-3 ,\t5 , 7-9x2  "), (Frames{1, 2, 3, 5, 7, 9}));
    EXPECT_EQ(parseFrameList("\n4\n"), Frames{4});
}

TEST(FrameList, ResultIsAscendingWithoutDuplicates) {
    EXPECT_EQ(parseFrameList("5,1-3,2,3-4"), (Frames{1, 2, 3, 4, 5}));
    EXPECT_EQ(parseFrameList("9,9,9"), Frames{9});
    EXPECT_EQ(parseFrameList("10-20x5,1-20x10"), (Frames{1, 10, 11, 15, 20}));
}

TEST(FrameList, LeadingZerosAreTheSameFrame) {
    EXPECT_EQ(parseFrameList("007"), Frames{7});
    EXPECT_EQ(parseFrameList("-007"), Frames{-7});
    EXPECT_EQ(parseFrameList("0001-0003x02"), (Frames{1, 3}));
}

TEST(FrameList, ThirtyTwoBitExtremesWithoutOverflow) {
    EXPECT_EQ(parseFrameList("-2147483648"), Frames{kMin});
    EXPECT_EQ(parseFrameList("2147483647"), Frames{kMax});
    EXPECT_EQ(parseFrameList("2147483646-2147483647"), (Frames{kMax - 1, kMax}));
    // The next frame after the last would overflow a 32-bit counter.
    EXPECT_EQ(parseFrameList("2147483640-2147483647x5"), (Frames{2147483640, 2147483645}));
    EXPECT_EQ(parseFrameList("-2147483648-2147483647x2147483647"), (Frames{kMin, -1, kMax - 1}));
}

TEST(FrameList, AMillionFramesIsTheLimitCountedAsWritten) {
    EXPECT_EQ(parseFrameList("1-1000000").size(), kMaxFrameListFrames);
    EXPECT_EQ(
        parseError("0-1000000"),
        "--frames \"0-1000000\": more than 1000000 frames: \"0-1000000\" at column 1 brings the count to 1000001");
    // Duplicates count: the limit bounds the work before they are removed.
    EXPECT_EQ(parseError("1-500000, 1-500001"),
              "--frames \"1-500000, 1-500001\": more than 1000000 frames: \"1-500001\" at column 11 brings the "
              "count to 1000001");
    EXPECT_EQ(parseError("-2147483648-2147483647"),
              "--frames \"-2147483648-2147483647\": more than 1000000 frames: \"-2147483648-2147483647\" at column 1 "
              "brings the count to 4294967296");
}

// The fuzzer's reproducers (tests/data/fuzz-regressions/frame_list/): lists of 2.8 and 8.2
// million frames that were made whole and sorted (13 s under ASan) are refused at once.
TEST(FrameList, TheFuzzersLongListsAreRefusedBeforeTheyAreMade) {
    for (const char* name : {"2818142-frames.txt", "8208101-frames-out-of-range.txt"}) {
        std::ifstream in(std::string(VERSOR_SOURCE_DIR) + "/tests/data/fuzz-regressions/frame_list/" + name);
        std::string text;
        ASSERT_TRUE(std::getline(in, text)) << name;
        EXPECT_NE(parseError(text).find("more than 1000000 frames"), std::string::npos) << name;
    }
}

TEST(FrameList, StepErrorMessageQuotesTheTextAndPointsAtTheStep) {
    const SequenceError error = sequenceErrorOf([] { parseFrameList("1-20x0", "--frames"); });
    EXPECT_STREQ(error.what(),
                 "--frames \"1-20x0\": a step must be a positive integer, found \"0\" at column 6\n"
                 "    1-20x0\n"
                 "         ^");
    EXPECT_EQ(error.column(), 6u);
    EXPECT_EQ(error.text(), "1-20x0");
    EXPECT_EQ(error.origin(), "--frames");
    EXPECT_EQ(error.reason(), "a step must be a positive integer, found \"0\" at column 6");
}

TEST(FrameList, StepMustBeAPositiveInteger) {
    EXPECT_EQ(parseError("1-20x-2"),
              "--frames \"1-20x-2\": a step must be a positive integer, found \"-2\" at column 6");
    EXPECT_EQ(parseError("1-20x"), "--frames \"1-20x\": a step must be a positive integer, found nothing at column 6");
    EXPECT_EQ(parseError("1-20xa,5"),
              "--frames \"1-20xa,5\": a step must be a positive integer, found \"a\" at column 6");
    EXPECT_EQ(parseError("1-20x,5"),
              "--frames \"1-20x,5\": a step must be a positive integer, found \",\" at column 6");
    EXPECT_EQ(parseError("1-10x2147483648"),
              "--frames \"1-10x2147483648\": a step must be at most 2147483647, found \"2147483648\" at column 6");
}

TEST(FrameList, DefaultOriginNamesAFrameList) {
    EXPECT_EQ(firstLine(sequenceErrorOf([] { parseFrameList("x"); }).what()),
              "frame list \"x\": expected a frame number, found \"x\" at column 1");
}

TEST(FrameList, EmptyTextIsAnError) {
    EXPECT_EQ(parseError(""),
              "--frames \"\": the list is empty: expected frames such as \"12\", \"1-240\" or \"1-240x2\"");
    const SequenceError blank = sequenceErrorOf([] { parseFrameList("   "); });
    EXPECT_EQ(blank.column(), 4u);  // one past the end: found nothing
}

TEST(FrameList, EmptyItemIsAnError) {
    EXPECT_EQ(parseError("1,,2"),
              "--frames \"1,,2\": expected a frame or a range, found \",\" at column 3 (an empty item)");
    EXPECT_EQ(parseError("1,"),
              "--frames \"1,\": expected a frame or a range, found nothing at column 3 (an empty item)");
    EXPECT_EQ(parseError(",1"),
              "--frames \",1\": expected a frame or a range, found \",\" at column 1 (an empty item)");
    EXPECT_EQ(parseError("1, ,2"),
              "--frames \"1, ,2\": expected a frame or a range, found \",\" at column 4 (an empty item)");
}

TEST(FrameList, JunkIsAnErrorNamingWhatWasExpected) {
    EXPECT_EQ(parseError("abc"), "--frames \"abc\": expected a frame number, found \"abc\" at column 1");
    EXPECT_EQ(parseError("+5"), "--frames \"+5\": expected a frame number, found \"+5\" at column 1");
    EXPECT_EQ(parseError("5a"),
              "--frames \"5a\": expected \"-\", \",\" or the end of the list after \"5\", found \"a\" at column 2");
    EXPECT_EQ(
        parseError("1-10a, 20"),
        "--frames \"1-10a, 20\": expected \"x\", \",\" or the end of the list after \"1-10\", found \"a\" at column 5");
    EXPECT_EQ(parseError("1-10x2y"),
              "--frames \"1-10x2y\": expected \",\" or the end of the list after \"1-10x2\", found \"y\" at column 7");
    EXPECT_EQ(
        parseError("1-10X2"),
        "--frames \"1-10X2\": expected \"x\", \",\" or the end of the list after \"1-10\", found \"X2\" at column 5");
    EXPECT_EQ(parseError("1 2"),
              "--frames \"1 2\": expected \"-\", \",\" or the end of the list after \"1\", found \"2\" at column 3");
    EXPECT_EQ(parseError("1;2"),
              "--frames \"1;2\": expected \"-\", \",\" or the end of the list after \"1\", found \";2\" at column 2");
}

TEST(FrameList, RangeNeedsANumberAfterTheDash) {
    EXPECT_EQ(parseError("5-"), "--frames \"5-\": expected a number after \"5-\", found nothing at column 3");
    EXPECT_EQ(parseError("5--"), "--frames \"5--\": expected a number after \"5-\", found \"-\" at column 3");
    EXPECT_EQ(parseError("5-x2"), "--frames \"5-x2\": expected a number after \"5-\", found \"x2\" at column 3");
    EXPECT_EQ(parseError("--5"), "--frames \"--5\": expected a frame number, found \"--5\" at column 1");
}

TEST(FrameList, StepWithoutARangeIsAnError) {
    EXPECT_EQ(parseError("5x2"),
              "--frames \"5x2\": a step needs a range such as \"1-240x2\", found \"x2\" after \"5\" at column 2");
}

TEST(FrameList, SpacesInsideARangePointAtTheSpace) {
    EXPECT_EQ(
        parseError("1 - 10"),
        "--frames \"1 - 10\": expected \"-\", \",\" or the end of the list after \"1\", found \" - 10\" at column 2 "
        "(ranges are written without spaces, e.g. \"1-240x2\")");
    EXPECT_EQ(
        parseError("1-10 x2"),
        "--frames \"1-10 x2\": expected \"x\", \",\" or the end of the list after \"1-10\", found \" x2\" at column 5 "
        "(ranges are written without spaces, e.g. \"1-240x2\")");
    EXPECT_EQ(parseError("1- 10"),
              "--frames \"1- 10\": expected a number after \"1-\", found \" 10\" at column 3 "
              "(ranges are written without spaces, e.g. \"1-240x2\")");
}

TEST(FrameList, LookalikeDashIsNamed) {
    // U+2013 EN DASH, as word processors turn "1-10" into.
    EXPECT_EQ(parseError("1\u201310"),
              "--frames \"1\u201310\": expected \"-\", \",\" or the end of the list after \"1\", found \"\u201310\" at "
              "column 2 (\"\u2013\" is not the ASCII hyphen-minus \"-\")");
    EXPECT_NE(parseError("\u22125").find("(\"\u2212\" is not the ASCII hyphen-minus \"-\")"), std::string::npos);
}

TEST(FrameList, RangeThatEndsBeforeItStartsIsAnError) {
    EXPECT_EQ(parseError("10-1"),
              "--frames \"10-1\": a range must not end before it starts, found \"10-1\" (10 > 1) at column 1");
    EXPECT_EQ(parseError(" 3, 10-1x2"),
              "--frames \" 3, 10-1x2\": a range must not end before it starts, found \"10-1x2\" (10 > 1) at column 5");
    EXPECT_EQ(parseError("-1--5"),
              "--frames \"-1--5\": a range must not end before it starts, found \"-1--5\" (-1 > -5) at column 1");
}

TEST(FrameList, NumbersBeyondThirtyTwoBitsAreAnError) {
    EXPECT_EQ(parseError("2147483648"),
              "--frames \"2147483648\": a frame number must be from -2147483648 to 2147483647, found \"2147483648\" at "
              "column 1");
    EXPECT_EQ(
        parseError("1--2147483649"),
        "--frames \"1--2147483649\": a frame number must be from -2147483648 to 2147483647, found \"-2147483649\" "
        "at column 3");
    // Far beyond 64 bits too: the value saturates rather than wrapping around.
    EXPECT_EQ(parseError("1,99999999999999999999999"),
              "--frames \"1,99999999999999999999999\": a frame number must be from -2147483648 to 2147483647, found "
              "\"99999999999999999999999\" at column 3");
}

TEST(FrameList, FormatCompressesRuns) {
    EXPECT_EQ(formatFrameList(Frames{}), "");
    EXPECT_EQ(formatFrameList(Frames{5}), "5");
    EXPECT_EQ(formatFrameList(Frames{1, 2}), "1-2");
    EXPECT_EQ(formatFrameList(Frames{1, 5}), "1, 5");
    EXPECT_EQ(formatFrameList(Frames{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 12, 14, 16, 18, 20}), "1-10, 12-20x2");
    EXPECT_EQ(formatFrameList(Frames{1, 3, 5, 6, 7, 20}), "1-5x2, 6-7, 20");
    EXPECT_EQ(formatFrameList(range(-5, -1)), "-5--1");
    EXPECT_EQ(formatFrameList(Frames{kMin, -1, kMax - 1}), "-2147483648-2147483646x2147483647");
    EXPECT_EQ(formatFrameList(Frames{kMin, kMax}), "-2147483648, 2147483647");
}

TEST(FrameList, FormatKeepsTheOrderOfAnUnsortedList) {
    EXPECT_EQ(formatFrameList(Frames{5, 3, 1}), "5, 3, 1");
    EXPECT_EQ(formatFrameList(Frames{3, 3, 4}), "3, 3-4");
}

TEST(FrameList, FormatStopsAfterMaxItems) {
    EXPECT_EQ(formatFrameList(Frames{1, 3, 10, 20}, 2), "1, 3, ...");
    EXPECT_EQ(formatFrameList(Frames{1, 3, 10, 20}, 4), "1, 3, 10, 20");
    EXPECT_EQ(formatFrameList(Frames{1, 3}, 0), "...");
    EXPECT_EQ(formatFrameList(Frames{}, 0), "");
}

TEST(FrameList, FormatParsesBackToTheSameList) {
    std::mt19937 random(20261213);
    for (int trial = 0; trial < 300; ++trial) {
        std::set<std::int32_t> chosen;
        const int base = std::uniform_int_distribution<int>(-1000, 1000)(random);
        const int items = std::uniform_int_distribution<int>(1, 6)(random);
        for (int i = 0; i < items; ++i) {
            const int first = base + std::uniform_int_distribution<int>(0, 200)(random);
            const int length = std::uniform_int_distribution<int>(1, 12)(random);
            const int step = std::uniform_int_distribution<int>(1, 4)(random);
            for (int k = 0; k < length; ++k) chosen.insert(first + k * step);
        }
        if (trial % 10 == 0) chosen.insert(trial % 20 == 0 ? kMin : kMax);
        const Frames frames(chosen.begin(), chosen.end());
        const std::string text = formatFrameList(frames);
        EXPECT_EQ(parseFrameList(text), frames) << text;
    }
}

TEST(FrameList, FramesInsideTheAnimationPass) {
    EXPECT_NO_THROW(checkFramesInRange(parseFrameList("1,240"), 1, 240));
    EXPECT_NO_THROW(checkFramesInRange(Frames{}, 1, 240));
    EXPECT_NO_THROW(checkFramesInRange(Frames{-3}, -3, -3));
}

TEST(FrameList, FrameOutsideTheAnimationIsNamed) {
    const Frames frames = parseFrameList("0-300");
    const SequenceError error = sequenceErrorOf([&] { checkFramesInRange(frames, 1, 240, "0-300", "--frames"); });
    EXPECT_STREQ(
        error.what(),
        "--frames \"0-300\": frame 0 is outside the animation (frames 1-240); 61 frames of the list are outside "
        "it: 0, 241-300");
    EXPECT_EQ(error.column(), 0u);
    EXPECT_STREQ(sequenceErrorOf([] {
                     checkFramesInRange(Frames{5, 241}, 1, 240, "5,241");
                 }).what(),
                 "frame list \"5,241\": frame 241 is outside the animation (frames 1-240)");
}

TEST(FrameList, RangeCheckWithoutTextOmitsTheQuote) {
    EXPECT_STREQ(sequenceErrorOf([] {
                     checkFramesInRange(Frames{1, 3}, 1, 1, {}, "--frame");
                 }).what(),
                 "--frame: frame 3 is outside the animation (frame 1)");
}

TEST(FrameList, RangeCheckShortensALongListOfOutsiders) {
    const Frames frames = parseFrameList("-20--10x2,-5,1");
    const std::string message = sequenceErrorOf([&] { checkFramesInRange(frames, 0, 10); }).what();
    EXPECT_EQ(message,
              "frame list: frame -20 is outside the animation (frames 0-10); 7 frames of the list are outside it: "
              "-20--10x2, -5");
    const Frames scattered{-90, -70, -40, -1, 50, 160, 370};  // no two steps alike: no runs
    EXPECT_NE(std::string(sequenceErrorOf([&] { checkFramesInRange(scattered, 0, 10); }).what())
                  .find("7 frames of the list are outside it: -90, -70, -40, -1, ..."),
              std::string::npos);
}

TEST(FrameList, EmptyAnimationRangeIsAnError) {
    try {
        checkFramesInRange(Frames{1}, 5, 4);
        ADD_FAILURE() << "expected an Error";
    } catch (const SequenceError&) {
        ADD_FAILURE() << "a bad range is the scene's fault, not the list's";
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "the animation's frame range is empty: first frame 5 > last frame 4");
    }
}

}  // namespace
}  // namespace versor
