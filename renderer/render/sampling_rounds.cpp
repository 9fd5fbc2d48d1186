#include "renderer/render/sampling_rounds.h"

#include <algorithm>
#include <cassert>

namespace versor {

std::vector<std::uint32_t> samplingRoundEnds(std::uint32_t minSamples, std::uint32_t maxSamples) {
    assert(minSamples >= 1 && minSamples <= maxSamples);
    std::vector<std::uint32_t> ends = {minSamples};
    while (ends.back() < maxSamples) {
        const std::uint32_t count = ends.back();
        const std::uint32_t next = (count + std::max(kMinRoundSamples, count / 4) + 3) / 4 * 4;
        ends.push_back(std::min(next, maxSamples));
    }
    return ends;
}

}  // namespace versor
