// The rounds of an adaptively sampled frame: every active pixel is brought to a round's sample
// count, then the pixels that have converged stop (renderer/film/convergence.h). The counts are
// fixed by the minimum and maximum alone, never by timing or by threads, so the frame is the
// same at any thread count, and a pixel that stops at n samples took exactly samples 0 .. n - 1,
// the numbers a fixed-spp render of n samples draws.
#pragma once

#include <cstdint>
#include <vector>

namespace versor {

/// The sample counts at the ends of the rounds, rising to `maxSamples`: the first is
/// `minSamples`, the next ones the powers of two above it, the last `maxSamples`. Powers of two
/// because the sampler's points are fully stratified there (the first 2^k samples of a pixel
/// form a (0, k, 2)-net; sampling/pixel_sampler.h): measured on the Cornell box at 128x128 and a
/// threshold of 0.03, pixels stopped at rounds of a quarter more (16, 32, 48, 64, 80, 100, ...)
/// had a relMSE 0.83 of a plain render's at the same mean spp, at powers of two 0.92, though the
/// doubling overshoots more (benchmarks/adaptive_sampling.sh).
std::vector<std::uint32_t> samplingRoundEnds(std::uint32_t minSamples, std::uint32_t maxSamples);

}  // namespace versor
