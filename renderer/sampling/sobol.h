// The first two dimensions of the Sobol sequence, which together form a (0,2)-sequence in base 2:
// every aligned block of 2^m consecutive points is a (0,m,2)-net, i.e. each of the 2^m
// elementary intervals of any shape 2^-a x 2^-(m-a) holds exactly one point. The sampler Owen-
// scrambles these per dimension pair (renderer/sampling/pixel_sampler.h).
#pragma once

#include <cstdint>

#include "renderer/sampling/hash.h"

namespace versor {

/// Two unsigned 32-bit coordinates of one Sobol point, as fixed-point fractions of 2^32.
struct SobolPoint {
    std::uint32_t x = 0, y = 0;
};

/// Sobol point `index` of dimensions 0 and 1. Dimension 0's generator matrix is the identity
/// reversed (the van der Corput sequence, a bit reversal); dimension 1's (primitive polynomial
/// x + 1) is the Pascal matrix mod 2, whose columns follow v_{k+1} = v_k ^ (v_k >> 1) from
/// v_0 = 2^31.
constexpr SobolPoint sobol02(std::uint32_t index) {
    const std::uint32_t x = reverseBits32(index);
    std::uint32_t y = 0;
    for (std::uint32_t v = 0x80000000u; index != 0; index >>= 1, v ^= v >> 1)
        if (index & 1u) y ^= v;
    return {x, y};
}

/// Maps a 32-bit fixed-point fraction to a float in [0, 1): the top 24 bits are exactly
/// representable, so the result never rounds up to 1 and elementary intervals down to 2^-24
/// keep their points.
constexpr float fixedToUnitFloat(std::uint32_t bits) { return float(bits >> 8) * 0x1p-24f; }

}  // namespace versor
