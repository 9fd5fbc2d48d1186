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

/// Sobol point `index` of dimensions 0 and 1. Dimension 0's generator matrix is the identity
/// reversed (the van der Corput sequence, a bit reversal).
constexpr SobolPoint sobol02(std::uint32_t index) { return {reverseBits32(index), reverseBits32(sobol1Reversed(index))}; }

/// Maps a 32-bit fixed-point fraction to a float in [0, 1): the top 24 bits are exactly
/// representable, so the result never rounds up to 1 and elementary intervals down to 2^-24
/// keep their points.
template <UnsignedLanes U>
constexpr auto fixedToUnitFloat(U bits) {
    return toFloat(IntOf<FloatOfUInt<U>>(bits >> 8)) * 0x1p-24f;
}

}  // namespace versor
