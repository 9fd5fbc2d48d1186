// The comma-separated numbers of --axis and --background: what is read and what is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "renderer/core/number_list.h"

namespace versor {
namespace {

TEST(NumberList, ReadsSignedNumbersWithExponentsAndSpaces) {
    EXPECT_EQ(parseNumberList("0,1,0.2"), (std::vector<double>{0, 1, 0.2}));
    EXPECT_EQ(parseNumberList(" -1.5 , +.25,2e-3 "), (std::vector<double>{-1.5, 0.25, 2e-3}));
    EXPECT_EQ(parseNumberList("7"), (std::vector<double>{7}));
}

TEST(NumberList, BeyondTheDoubleRangeIsInfinity) {
    const auto numbers = parseNumberList("1e999,-1e999");
    ASSERT_TRUE(numbers);
    EXPECT_TRUE(std::isinf((*numbers)[0]) && (*numbers)[0] > 0);
    EXPECT_TRUE(std::isinf((*numbers)[1]) && (*numbers)[1] < 0);
}

TEST(NumberList, RefusesAnythingButNumbers) {
    for (const char* bad : {"", ",", "0,1,", ",1", "1,,2", "nan", "inf", "0x10", "1,two", "1 2", "1.2.3", "e5"})
        EXPECT_FALSE(parseNumberList(bad)) << "\"" << bad << "\"";
}

}  // namespace
}  // namespace versor
