// Integer hashing for the sampler: a strong 64-bit finalizer to turn structured keys (seed, frame,
// pixel, dimension) into independent-looking seeds, and the Owen-scrambling permutations of
// Burley's "Practical Hash-based Owen Scrambling" (JCGT 2020). Everything here is constexpr and
// branch-free so a seed depends only on its key, never on thread or tile order. The scramble is
// written once over the unsigned lane type (std::uint32_t for one sample, UInt8 for eight: see
// renderer/math/lanes.h, which also has the bit reversal).
#pragma once

#include <cstdint>

#include "renderer/math/lanes.h"

namespace versor {

/// Stafford's "Mix13" 64-bit finalizer (the one SplitMix64 uses): a bijection with full
/// avalanche, so keys differing in one bit give unrelated outputs.
constexpr std::uint64_t mixBits64(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

/// Absorbs one more key word into a running hash. The word is mixed on its own first, so that
/// (h, a) then b and (h, b) then a hash differently and small words (pixel coordinates) still
/// flip about half the bits.
constexpr std::uint64_t hashCombine(std::uint64_t h, std::uint64_t word) {
    return mixBits64(h ^ mixBits64(word + 0x9e3779b97f4a7c15ULL));
}

/// Owen scrambling of a bit-REVERSED 32-bit value: a hash in which every output bit depends only
/// on the input bits below it (x ^= x * even, x += c, x *= odd all have that property), which is
/// exactly the structure of a base-2 Owen scramble read in reversed order. This is Vegdahl's
/// improved Laine-Karras hash ("Building a Better LK Hash", 2021), which mixes far better than
/// the constants in Burley's paper; like them it wants a well-hashed seed.
template <UnsignedLanes U>
constexpr U owenScrambleReversed(U x, std::uint32_t seed) {
    x ^= x * 0x3d20adeau;
    x += seed;
    x *= (seed >> 16) | 1u;
    x ^= x * 0x05526c56u;
    x ^= x * 0x53a22864u;
    return x;
}

/// Nested uniform (Owen) scramble of a value in [0, 2^32), read as the binary fraction x / 2^32:
/// each bit is flipped by a random function of the bits above it. Applied to a (0,m,2)-net's
/// coordinates it yields another (0,m,2)-net. Applied to a sample index it maps the aligned
/// block [0, 2^k) onto another aligned block of 2^k indices (bits >= k depend only on bits
/// above them, all zero), so the first 2^k samples stay a whole block of the sequence.
constexpr std::uint32_t nestedUniformScramble(std::uint32_t x, std::uint32_t seed) {
    return reverseBits32(owenScrambleReversed(reverseBits32(x), seed));
}

}  // namespace versor
