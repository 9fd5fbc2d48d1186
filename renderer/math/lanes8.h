// The eight-lane primitives that need AVX2 instructions, for the translation units that compute
// eight lanes (the wide shading kernel and its tests), which are compiled with -mavx2 as a whole
// and only called after a runtime check that the processor has it (see renderer/math/lanes.h).
// Processors without x86 intrinsics have no eight-lane code (renderer/math/lane_support.h).
#pragma once

#include "renderer/math/lane_support.h"

#if VERSOR_HAS_EIGHT_LANES

#ifndef __AVX2__
#error "renderer/math/lanes8.h is for translation units compiled with VERSOR_EIGHT_LANE_OPTIONS (-mavx2)"
#endif

#include <cstring>

#include <immintrin.h>

#include "renderer/math/lanes.h"

namespace versor {

template <>
inline Float8 squareRoot<Float8>(Float8 x) {
    return (Float8)_mm256_sqrt_ps((__m256)x);
}
template <>
inline bool anyLane<Int8>(Int8 m) {
    return _mm256_movemask_ps((__m256)m) != 0;
}

// Bit reversal of each lane: the bytes reversed by a shuffle, each byte's nibbles reversed and
// swapped by two 16-entry table lookups (PSHUFB).
template <>
inline UInt8 reverseBits32<UInt8>(UInt8 x) {
    // Byte tables in 32-bit words (little-endian), the same in both 128-bit halves.
    const auto table = [](unsigned a, unsigned b, unsigned c, unsigned d) {
        return _mm256_setr_epi32(int(a), int(b), int(c), int(d), int(a), int(b), int(c), int(d));
    };
    const __m256i byteSwap = table(0x00010203u, 0x04050607u, 0x08090a0bu, 0x0c0d0e0fu);
    // rev4(n) << 4 and rev4(n) for each nibble n.
    const __m256i reversedHigh = table(0xc0408000u, 0xe060a020u, 0xd0509010u, 0xf070b030u);
    const __m256i reversedLow = table(0x0c040800u, 0x0e060a02u, 0x0d050901u, 0x0f070b03u);
    const __m256i swapped = _mm256_shuffle_epi8((__m256i)x, byteSwap);
    const __m256i nibbles = _mm256_set1_epi8(0x0f);
    const __m256i low = _mm256_and_si256(swapped, nibbles);
    const __m256i high = _mm256_and_si256(_mm256_srli_epi32(swapped, 4), nibbles);
    return (UInt8)_mm256_or_si256(_mm256_shuffle_epi8(reversedHigh, low), _mm256_shuffle_epi8(reversedLow, high));
}

namespace lanes8 {

inline Float8 load(const float* p) {
    Float8 v;
    std::memcpy(&v, p, sizeof v);
    return v;
}
inline Int8 load(const std::int32_t* p) {
    Int8 v;
    std::memcpy(&v, p, sizeof v);
    return v;
}
inline void store(float* p, Float8 v) { std::memcpy(p, &v, sizeof v); }

/// base[index] in each lane, from memory.
inline Float8 gather(const float* base, Int8 index) { return (Float8)_mm256_i32gather_ps(base, (__m256i)index, 4); }
inline Int8 gather(const std::int32_t* base, Int8 index) {
    // The masked gather with every lane on: GCC 12 warns that the unmasked one reads its
    // undefined source register.
    return (Int8)_mm256_mask_i32gather_epi32(_mm256_setzero_si256(), base, (__m256i)index, _mm256_set1_epi32(-1), 4);
}
inline Double8 gather(const double* base, Int8 index) {
    const __m256i i = (__m256i)index;
    const __m256d all = _mm256_castsi256_pd(_mm256_set1_epi64x(-1));
    const __m256d low = _mm256_mask_i32gather_pd(_mm256_setzero_pd(), base, _mm256_castsi256_si128(i), all, 8);
    const __m256d high = _mm256_mask_i32gather_pd(_mm256_setzero_pd(), base, _mm256_extracti128_si256(i, 1), all, 8);
    Double8 r;
    std::memcpy(&r, &low, 32);
    std::memcpy(reinterpret_cast<char*>(&r) + 32, &high, 32);
    return r;
}
/// column[index] in each lane for a column of (at least) eight entries, by a lane permutation
/// of one register: faster than a gather from memory.
inline Float8 permute(const float* column, Int8 index) {
    return (Float8)_mm256_permutevar8x32_ps((__m256)load(column), (__m256i)index);
}
inline Int8 permute(const std::int32_t* column, Int8 index) {
    return (Int8)_mm256_permutevar8x32_epi32((__m256i)load(column), (__m256i)index);
}

}  // namespace lanes8
}  // namespace versor

#endif
