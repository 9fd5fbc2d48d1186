#include "renderer/render/sampling_rounds.h"

#include <algorithm>
#include <bit>
#include <cassert>

namespace versor {

std::vector<std::uint32_t> samplingRoundEnds(std::uint32_t minSamples, std::uint32_t maxSamples) {
    assert(minSamples >= 1 && minSamples <= maxSamples && maxSamples <= (1u << 31));
    std::vector<std::uint32_t> ends = {minSamples};
    while (ends.back() < maxSamples) ends.push_back(std::min(std::bit_ceil(ends.back() + 1), maxSamples));
    return ends;
}

}  // namespace versor
