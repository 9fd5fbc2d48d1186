#include "renderer/core/duration_text.h"

#include <gtest/gtest.h>

#include <limits>

namespace versor {
namespace {

TEST(DurationText, ShowsTenthsOfASecondUnderAMinute) {
    EXPECT_EQ(formatSeconds(0.0), "0.0 s");
    EXPECT_EQ(formatSeconds(-0.0), "0.0 s");
    EXPECT_EQ(formatSeconds(0.04), "0.0 s");
    EXPECT_EQ(formatSeconds(0.05001), "0.1 s");
    EXPECT_EQ(formatSeconds(0.5), "0.5 s");
    EXPECT_EQ(formatSeconds(12.34), "12.3 s");
    EXPECT_EQ(formatSeconds(59.9), "59.9 s");
    EXPECT_EQ(formatSeconds(59.94), "59.9 s");
}

// Tenths would print 59.96 s as "60.0 s"; it is a minute, and says so.
TEST(DurationText, StartsTheMinutesWhereTenthsWouldReachSixty) {
    EXPECT_EQ(formatSeconds(59.95), "1:00 min");
    EXPECT_EQ(formatSeconds(59.99), "1:00 min");
    EXPECT_EQ(formatSeconds(60.0), "1:00 min");
}

TEST(DurationText, CutsTheSecondsOfMinutesAndHoursAsAClockDoes) {
    EXPECT_EQ(formatSeconds(61.9), "1:01 min");
    EXPECT_EQ(formatSeconds(605.0), "10:05 min");
    EXPECT_EQ(formatSeconds(3599.99), "59:59 min");
    EXPECT_EQ(formatSeconds(3600.0), "1:00:00 h");
    EXPECT_EQ(formatSeconds(7384.5), "2:03:04 h");
    EXPECT_EQ(formatSeconds(100 * 3600.0 + 59), "100:00:59 h");
}

TEST(DurationText, ShowsBadDurationsForWhatTheyAre) {
    EXPECT_EQ(formatSeconds(-1.3), "-1.3 s");
    EXPECT_EQ(formatSeconds(-65.0), "-1:05 min");
    EXPECT_EQ(formatSeconds(std::numeric_limits<double>::quiet_NaN()), "unknown");
    EXPECT_EQ(formatSeconds(std::numeric_limits<double>::infinity()), "unknown");
    EXPECT_EQ(formatSeconds(-std::numeric_limits<double>::infinity()), "unknown");
    // Far past any int: no overflow.
    EXPECT_EQ(formatSeconds(3600.0 * 1e12), "1000000000000:00:00 h");
}

}  // namespace
}  // namespace versor
