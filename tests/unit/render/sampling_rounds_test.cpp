#include "renderer/render/sampling_rounds.h"

#include <gtest/gtest.h>

namespace versor {
namespace {

TEST(SamplingRounds, RiseFromTheMinimumThroughThePowersOfTwoToTheMaximum) {
    EXPECT_EQ(samplingRoundEnds(16, 100), (std::vector<std::uint32_t>{16, 32, 64, 100}));
    EXPECT_EQ(samplingRoundEnds(24, 128), (std::vector<std::uint32_t>{24, 32, 64, 128}));
    EXPECT_EQ(samplingRoundEnds(1, 5), (std::vector<std::uint32_t>{1, 2, 4, 5}));
    EXPECT_EQ(samplingRoundEnds(16, 1 << 24).size(), 21u);
}

TEST(SamplingRounds, OneRoundWhenTheMinimumIsTheMaximum) {
    EXPECT_EQ(samplingRoundEnds(8, 8), (std::vector<std::uint32_t>{8}));
    EXPECT_EQ(samplingRoundEnds(1, 1), (std::vector<std::uint32_t>{1}));
}

}  // namespace
}  // namespace versor
