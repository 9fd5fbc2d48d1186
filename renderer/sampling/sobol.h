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

namespace sobol_detail {

// Dimension 1's generator matrix applied one byte of the index at a time: table[b][byte] is the
// XOR of the matrix columns that the set bits of `byte` select when it is byte b of the index.
// Four lookups replace a loop over up to 32 bits (the shuffled indices the sampler passes have
// random high bits, so the loop would usually run all 32 times). `reversed` holds the same
// values bit-reversed, for the sampler, which Owen-scrambles in the bit-reversed domain.
struct Dimension1Tables {
    std::uint32_t table[4][256] = {};
    std::uint32_t reversed[4][256] = {};
    // For a bit-reversed index r: byte b of r's share of reverseBits32(r) (low half) and of
    // sobol1Reversed(reverseBits32(r)) (high half). Both maps are linear over GF(2), so the
    // XOR of four lookups gives the pair without reversing r first (sobolPairFromReversed).
    std::uint64_t pairFromReversed[4][256] = {};
};

constexpr Dimension1Tables makeDimension1Tables() {
    Dimension1Tables tables;
    std::uint32_t columns[32] = {};
    std::uint32_t v = 0x80000000u;
    for (int k = 0; k < 32; ++k, v ^= v >> 1) columns[k] = v;
    for (int b = 0; b < 4; ++b)
        for (int byte = 0; byte < 256; ++byte)
            for (int bit = 0; bit < 8; ++bit)
                if (byte & (1 << bit)) {
                    tables.table[b][byte] ^= columns[8 * b + bit];
                    tables.reversed[b][byte] ^= reverseBits32(columns[8 * b + bit]);
                    // Bit 8b + bit of r is bit 31 - 8b - bit of the index it stands for.
                    const int indexBit = 31 - (8 * b + bit);
                    tables.pairFromReversed[b][byte] ^=
                        (std::uint64_t(reverseBits32(columns[indexBit])) << 32) | (1u << indexBit);
                }
    return tables;
}

inline constexpr Dimension1Tables kDimension1 = makeDimension1Tables();

}  // namespace sobol_detail

/// Sobol point `index` of dimensions 0 and 1. Dimension 0's generator matrix is the identity
/// reversed (the van der Corput sequence, a bit reversal); dimension 1's (primitive polynomial
/// x + 1) is the Pascal matrix mod 2, whose columns follow v_{k+1} = v_k ^ (v_k >> 1) from
/// v_0 = 2^31.
constexpr SobolPoint sobol02(std::uint32_t index) {
    const auto& t = sobol_detail::kDimension1.table;
    const std::uint32_t y = t[0][index & 0xffu] ^ t[1][(index >> 8) & 0xffu] ^ t[2][(index >> 16) & 0xffu] ^
                            t[3][index >> 24];
    return {reverseBits32(index), y};
}

/// reverseBits32(sobol02(index).y), straight from tables of reversed columns: what the sampler
/// feeds to owenScrambleReversed, without reversing the coordinate first.
constexpr std::uint32_t sobol1Reversed(std::uint32_t index) {
    const auto& t = sobol_detail::kDimension1.reversed;
    return t[0][index & 0xffu] ^ t[1][(index >> 8) & 0xffu] ^ t[2][(index >> 16) & 0xffu] ^ t[3][index >> 24];
}

/// For r = reverseBits32(index): index in the low half and sobol1Reversed(index) in the high
/// half, from four table lookups on the bytes of r. The sampler's index shuffle ends in the
/// reversed domain, so this spares it a bit reversal and the separate lookups.
constexpr std::uint64_t sobolPairFromReversed(std::uint32_t r) {
    const auto& t = sobol_detail::kDimension1.pairFromReversed;
    return t[0][r & 0xffu] ^ t[1][(r >> 8) & 0xffu] ^ t[2][(r >> 16) & 0xffu] ^ t[3][r >> 24];
}

/// Maps a 32-bit fixed-point fraction to a float in [0, 1): the top 24 bits are exactly
/// representable, so the result never rounds up to 1 and elementary intervals down to 2^-24
/// keep their points.
constexpr float fixedToUnitFloat(std::uint32_t bits) { return float(bits >> 8) * 0x1p-24f; }

}  // namespace versor
