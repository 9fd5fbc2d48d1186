#include "renderer/core/plural.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <limits>

namespace versor {
namespace {

TEST(Plural, OneIsSingularAndEveryOtherCountPlural) {
    EXPECT_EQ(plural(1, "frame"), "1 frame");
    EXPECT_EQ(plural(0, "frame"), "0 frames");
    EXPECT_EQ(plural(2, "frame"), "2 frames");
    EXPECT_EQ(plural(-1, "turn"), "-1 turn");
    EXPECT_EQ(plural(-2, "turn"), "-2 turns");
    EXPECT_EQ(plural(1, "finished frame"), "1 finished frame");
    EXPECT_EQ(plural(std::size_t{11}, "pixel"), "11 pixels");
}

TEST(Plural, CountsOfEveryWidthAreWrittenWhole) {
    EXPECT_EQ(plural(std::numeric_limits<std::uint64_t>::max(), "ray"), "18446744073709551615 rays");
    EXPECT_EQ(plural(std::numeric_limits<std::int64_t>::min(), "ray"), "-9223372036854775808 rays");
    // The largest unsigned value is not -1: it is plural.
    EXPECT_EQ(nounFor(std::numeric_limits<unsigned>::max(), "ray"), "rays");
}

// The turntable's "{:g} turn{}": fractions are plural, whole turns of 1 and -1 are not.
TEST(Plural, FractionsAreWrittenAsGAndOnlyPlusOrMinusOneIsSingular) {
    EXPECT_EQ(plural(1.0, "turn"), "1 turn");
    EXPECT_EQ(plural(-1.0, "turn"), "-1 turn");
    EXPECT_EQ(plural(1.5, "turn"), "1.5 turns");
    EXPECT_EQ(plural(0.25, "turn"), "0.25 turns");
    EXPECT_EQ(plural(2.0f, "turn"), "2 turns");
}

TEST(Plural, NounForLeavesTheCountToTheCaller) {
    EXPECT_EQ(nounFor(1, "frame"), "frame");
    EXPECT_EQ(nounFor(std::size_t{4}, "frame"), "frames");
    EXPECT_EQ(nounFor(0, "texture coordinate"), "texture coordinates");
}

}  // namespace
}  // namespace versor
