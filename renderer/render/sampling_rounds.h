// The rounds of an adaptively sampled frame: every active pixel is brought to a round's sample
// count, then the pixels that have converged stop (renderer/film/convergence.h). The counts are
// fixed by the minimum and maximum alone, never by timing or by threads, so the frame is the
// same at any thread count, and a pixel that stops at n samples took exactly samples 0 .. n - 1,
// the numbers a fixed-spp render of n samples draws.
#pragma once

#include <cstdint>
#include <vector>

namespace versor {

/// The fewest samples a round after the first adds.
inline constexpr std::uint32_t kMinRoundSamples = 16;

/// The sample counts at the ends of the rounds, rising to `maxSamples`: the first is
/// `minSamples`, each next one adds a quarter of the count so far (at least kMinRoundSamples,
/// rounded up to a multiple of 4 so that the half-sets stay equal). A quarter bounds the samples
/// a pixel takes past the round it converged in to 25% of them; more rounds would cost more
/// image-wide convergence passes and shorter path bundles.
std::vector<std::uint32_t> samplingRoundEnds(std::uint32_t minSamples, std::uint32_t maxSamples);

}  // namespace versor
