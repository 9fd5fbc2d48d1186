// The first two dimensions of the Sobol sequence, which together form a (0,2)-sequence in base 2:
// every aligned block of 2^m consecutive points is a (0,m,2)-net, i.e. each of the 2^m
// elementary intervals of any shape 2^-a x 2^-(m-a) holds exactly one point. The sampler Owen-
// scrambles these per dimension pair (renderer/sampling/pixel_sampler.h).
#pragma once

#include <cstdint>

#include "renderer/math/lanes.h"
#include "renderer/sampling/hash.h"

namespace versor {

/// Two unsigned 32-bit coordinates of one Sobol point, as fixed-point fractions of 2^32.
struct SobolPoint {
    std::uint32_t x = 0, y = 0;
};

/// reverseBits32 of dimension 1 of Sobol point `index`: what the sampler feeds to
/// owenScrambleReversed, without reversing the coordinate first. Dimension 1's generator matrix
/// (primitive polynomial x + 1) is the Pascal matrix mod 2; by Lucas' theorem it has a 1 in row
/// j, column k exactly where the bits of j are a subset of those of k, so bit j of the reversed
/// coordinate is the XOR of the index bits k that are supersets of j: a superset-sum transform
/// over the five bits of a bit position, one shift, mask and XOR per bit. No tables, so eight
/// lanes compute it as one does.
template <UnsignedLanes U>
constexpr U sobol1Reversed(U index) {
    index ^= (index >> 1) & 0x55555555u;
    index ^= (index >> 2) & 0x33333333u;
    index ^= (index >> 4) & 0x0f0f0f0fu;
    index ^= (index >> 8) & 0x00ff00ffu;
    index ^= (index >> 16) & 0x0000ffffu;
    return index;
}

/// For r, a shuffled Sobol index bit-reversed (as the sampler's shuffle leaves it): the index
/// itself and sobol1Reversed of it.
template <UnsignedLanes U>
struct SobolIndexPair {
    U index, secondReversed;
};
template <UnsignedLanes U>
constexpr SobolIndexPair<U> sobolIndexPairFromReversed(U r) {
    const U index = reverseBits32(r);
    return {index, sobol1Reversed(index)};
}

namespace sobol_detail {

// Both maps of sobolIndexPairFromReversed are linear over GF(2) in the bits of r, so one lane
// computes them together by four lookups, byte b of r selecting the XOR of its bits' share:
// the index in the low half, sobol1Reversed of it in the high half. Eight lanes compute them
// as written above (a gather per byte would cost more than the bit operations).
struct PairTables {
    std::uint64_t fromByte[4][256] = {};
};
constexpr PairTables makePairTables() {
    PairTables tables;
    for (int b = 0; b < 4; ++b)
        for (int byte = 0; byte < 256; ++byte)
            for (int bit = 0; bit < 8; ++bit)
                if (byte & (1 << bit)) {
                    const std::uint32_t index = reverseBits32(std::uint32_t(1) << (8 * b + bit));
                    tables.fromByte[b][byte] ^= (std::uint64_t(sobol1Reversed(index)) << 32) | index;
                }
    return tables;
}
inline constexpr PairTables kPairTables = makePairTables();

}  // namespace sobol_detail

template <>
constexpr SobolIndexPair<std::uint32_t> sobolIndexPairFromReversed(std::uint32_t r) {
    const auto& t = sobol_detail::kPairTables.fromByte;
    const std::uint64_t pair = t[0][r & 0xffu] ^ t[1][(r >> 8) & 0xffu] ^ t[2][(r >> 16) & 0xffu] ^ t[3][r >> 24];
    return {std::uint32_t(pair), std::uint32_t(pair >> 32)};
}

/// Sobol point `index` of dimensions 0 and 1. Dimension 0's generator matrix is the identity
/// reversed (the van der Corput sequence, a bit reversal).
constexpr SobolPoint sobol02(std::uint32_t index) {
    return {reverseBits32(index), reverseBits32(sobol1Reversed(index))};
}

/// Maps a 32-bit fixed-point fraction to a float in [0, 1): the top 24 bits are exactly
/// representable, so the result never rounds up to 1 and elementary intervals down to 2^-24
/// keep their points.
template <UnsignedLanes U>
constexpr auto fixedToUnitFloat(U bits) {
    return toFloat(IntOf<FloatOfUInt<U>>(bits >> 8)) * 0x1p-24f;
}

}  // namespace versor
