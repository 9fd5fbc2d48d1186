#include "renderer/render/sampling_rounds.h"

#include <gtest/gtest.h>

namespace versor {
namespace {

TEST(SamplingRounds, RiseFromTheMinimumToTheMaximumByAQuarterAtLeastSixteen) {
    EXPECT_EQ(samplingRoundEnds(16, 100), (std::vector<std::uint32_t>{16, 32, 48, 64, 80, 100}));
    EXPECT_EQ(samplingRoundEnds(64, 200), (std::vector<std::uint32_t>{64, 80, 100, 128, 160, 200}));
    // A minimum off the multiples of four is brought back onto them.
    EXPECT_EQ(samplingRoundEnds(5, 30), (std::vector<std::uint32_t>{5, 24, 30}));
}

TEST(SamplingRounds, OneRoundWhenTheMinimumIsTheMaximum) {
    EXPECT_EQ(samplingRoundEnds(8, 8), (std::vector<std::uint32_t>{8}));
    EXPECT_EQ(samplingRoundEnds(1, 1), (std::vector<std::uint32_t>{1}));
}

TEST(SamplingRounds, LargeCountsGrowByAQuarter) {
    const std::vector<std::uint32_t> ends = samplingRoundEnds(16, 1 << 24);
    ASSERT_GT(ends.size(), 2u);
    for (std::size_t i = 1; i < ends.size(); ++i) {
        EXPECT_GT(ends[i], ends[i - 1]);
        EXPECT_LE(ends[i] - ends[i - 1], std::max<std::uint32_t>(16, ends[i - 1] / 4) + 3);
    }
    EXPECT_EQ(ends.back(), 1u << 24);
    EXPECT_LT(ends.size(), 70u);  // about log(2^20) / log(1.25) rounds
}

}  // namespace
}  // namespace versor
