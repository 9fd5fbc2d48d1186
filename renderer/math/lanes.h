// The lane types the shading is written over, once for both widths. A piece of shading code is a
// template over its float lane type F: with F = float it computes one path, as the scalar path
// tracer calls it; with F = Float8 (renderer/math/lanes8.h, eight AVX2 lanes) it computes eight,
// lane by lane, with the same IEEE operations in the same order, so both give the same bits
// (tests/unit/integrator/lane_pieces_test.cpp checks every shared piece on edge cases).
//
// Chosen design: plain templates over GCC's vector extensions. Arithmetic, comparisons and `?:`
// are spelled the same for `float` and for a GCC vector (a comparison gives a bool for one lane,
// an all-ones-or-zero int lane mask for eight), so a piece reads like scalar code; the few
// operations C++ has no common spelling for (square root, select, bit casts, conversions, "any
// lane") are the overloads below. Mitsuba 3's Dr.Jit arrays and pbrt-v4's one source for CPU and
// GPU solve a bigger problem (JIT, differentiation, device code); this needs no dependency.
//
// Two rules keep the eight-lane code correct:
//  - The translation units that compute eight lanes (the kernel, wide_diffuse_shading.cpp, and
//    its tests) are compiled with -mavx2 as a whole (VERSOR_EIGHT_LANE_OPTIONS in the top
//    CMakeLists.txt), so every function they compile, the shared pieces included, is AVX2
//    code. A vector passed by value travels in a register with AVX and in memory without it, so
//    a call between code compiled with and without AVX would read garbage; marking only some
//    functions for AVX2 left such calls wherever GCC chose not to inline. Those objects must
//    define nothing a one-lane caller could link to (the test eight_lanes.objects_define_only_
//    eight_lane_code checks their symbols), and the renderer calls the kernel only on a
//    processor with AVX2 (wideShadingSupported). The intrinsic-based primitives are explicit
//    specializations of function templates declared here, defined in lanes8.h.
//  - std::min(a, b) is b < a ? b : a, std::max(a, b) is a < b ? b : a: minimum() and maximum()
//    keep exactly those comparisons, so a NaN gives the same operand in every width.
#pragma once

#include <bit>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "renderer/math/vec3.h"

/// For a piece GCC would otherwise call out of line with one lane, where the call costs more
/// than the piece.
#define VERSOR_LANE_INLINE [[gnu::always_inline]] inline

namespace versor {

// ---- One lane: the scalar types.

/// The mask, signed integer and unsigned integer lane types that go with float lane type F.
template <typename F>
struct LaneTypes;
template <>
struct LaneTypes<float> {
    using Mask = bool;
    using Int = std::int32_t;
    using UInt = std::uint32_t;
    using Double = double;
};
/// The float lane type of unsigned lane type U.
template <typename U>
struct FloatOfUIntLanes {
    using Type = float;
};
template <typename F>
using MaskOf = typename LaneTypes<F>::Mask;
template <typename F>
using IntOf = typename LaneTypes<F>::Int;
template <typename F>
using UIntOf = typename LaneTypes<F>::UInt;
template <typename F>
using DoubleOf = typename LaneTypes<F>::Double;

/// c ? a : b, the compiler free to branch: for conditions that are nearly always the same.
inline float select(bool c, float a, float b) { return c ? a : b; }
/// c ? a : b by bit masks, never a branch: for conditions that are a coin toss (which wedge,
/// which half of the square), where a mispredicted branch costs more than the arithmetic on
/// both sides. With eight lanes it is select().
inline float blend(bool c, float a, float b) {
    const std::uint32_t mask = 0u - std::uint32_t(c);
    return std::bit_cast<float>((std::bit_cast<std::uint32_t>(a) & mask) | (std::bit_cast<std::uint32_t>(b) & ~mask));
}
inline std::int32_t select(bool c, std::int32_t a, std::int32_t b) { return c ? a : b; }
inline double select(bool c, double a, double b) { return c ? a : b; }

inline float absolute(float x) { return std::abs(x); }
inline float squareRoot(float x) { return std::sqrt(x); }
inline float minimum(float a, float b) { return b < a ? b : a; }
inline float maximum(float a, float b) { return a < b ? b : a; }
inline std::int32_t minimum(std::int32_t a, std::int32_t b) { return b < a ? b : a; }
/// sign(s) * |m|, by the sign bit (std::copysign's result, NaN signs included).
inline float copySign(float m, float s) { return std::copysign(m, s); }
inline bool anyLane(bool m) { return m; }
inline bool notLanes(bool m) { return !m; }
/// A double comparison's mask as a float lane mask.
inline bool narrowMask(bool m) { return m; }

inline std::uint32_t bitsOf(float x) { return std::bit_cast<std::uint32_t>(x); }
inline float floatFromBits(std::uint32_t x) { return std::bit_cast<float>(x); }
/// Conversions, each rounding as the C++ cast of one value does: float to int truncates
/// (undefined out of range, as the cast is; callers only convert values in range).
inline std::int32_t truncateToInt(float x) { return static_cast<std::int32_t>(x); }
inline float toFloat(std::int32_t x) { return static_cast<float>(x); }
inline float toFloat(double x) { return static_cast<float>(x); }
inline double toDouble(float x) { return static_cast<double>(x); }
inline double toDouble(std::int32_t x) { return static_cast<double>(x); }
inline std::int32_t truncateToInt(double x) { return static_cast<std::int32_t>(x); }

// ---- Eight lanes: GCC vectors. Their generic operations are defined here; the ones that need
// an intrinsic are declared here and specialized in lanes8.h, which only the eight-lane
// translation units include.

// These take and return vectors by value, which GCC notes would pass differently with AVX
// enabled; only translation units compiled with -mavx2 call them (see above).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

/// Eight floats, 32-bit ints, unsigned ints (one AVX2 register each) and doubles (two). Without
/// AVX, GCC aligns them to 16 bytes, with it to 32: a structure of them that one-lane code lays
/// out and eight-lane code reads is declared alignas(kEightLaneAlignment) (every one of its
/// members is a multiple of 32 bytes long, so the offsets agree too).
using Float8 = float __attribute__((vector_size(32)));
using Int8 = std::int32_t __attribute__((vector_size(32)));
using UInt8 = std::uint32_t __attribute__((vector_size(32)));
using Double8 = double __attribute__((vector_size(64)));
inline constexpr std::size_t kEightLaneAlignment = 32;
using Int64x8 = std::int64_t __attribute__((vector_size(64)));
template <>
struct FloatOfUIntLanes<UInt8> {
    using Type = Float8;
};
template <typename U>
using FloatOfUInt = typename FloatOfUIntLanes<U>::Type;
template <>
struct LaneTypes<Float8> {
    using Mask = Int8;  // all ones (true) or zero per lane, as a comparison of Float8 gives
    using Int = Int8;
    using UInt = UInt8;
    using Double = Double8;
};

/// Whether T is one of the eight-lane vector types.
template <typename T>
inline constexpr bool kIsVector8 = false;
template <>
inline constexpr bool kIsVector8<Float8> = true;
template <>
inline constexpr bool kIsVector8<Int8> = true;
template <>
inline constexpr bool kIsVector8<UInt8> = true;
template <>
inline constexpr bool kIsVector8<Double8> = true;

template <typename V>
requires kIsVector8<V> V select(Int8 m, V a, V b) {
    if constexpr (sizeof(V) == sizeof(Int8)) {
        return m ? a : b;
    } else {
        return __builtin_convertvector(m, Int64x8) ? a : b;  // a lane mask for 64-bit lanes
    }
}
inline Float8 blend(Int8 m, Float8 a, Float8 b) { return m ? a : b; }
inline Float8 absolute(Float8 x) { return (Float8)((UInt8)x & 0x7fffffffu); }
inline Float8 minimum(Float8 a, Float8 b) { return b < a ? b : a; }
inline Float8 maximum(Float8 a, Float8 b) { return a < b ? b : a; }
inline Int8 minimum(Int8 a, Int8 b) { return b < a ? b : a; }
inline Float8 copySign(float m, Float8 s) {
    return (Float8)(((UInt8)s & 0x80000000u) | (std::bit_cast<std::uint32_t>(std::abs(m))));
}
inline UInt8 bitsOf(Float8 x) { return (UInt8)x; }
inline Float8 floatFromBits(UInt8 x) { return (Float8)x; }
inline Int8 truncateToInt(Float8 x) { return __builtin_convertvector(x, Int8); }
inline Float8 toFloat(Int8 x) { return __builtin_convertvector(x, Float8); }
inline Float8 toFloat(Double8 x) { return __builtin_convertvector(x, Float8); }
inline Double8 toDouble(Float8 x) { return __builtin_convertvector(x, Double8); }
inline Double8 toDouble(Int8 x) { return __builtin_convertvector(x, Double8); }
inline Int8 truncateToInt(Double8 x) { return __builtin_convertvector(x, Int8); }
/// Square root and "any lane set" of eight lanes: specialized in lanes8.h.
template <typename V>
V squareRoot(V x) = delete;
template <typename M>
bool anyLane(M m) = delete;
template <>
inline Float8 squareRoot<Float8>(Float8 x);

template <>
inline bool anyLane<Int8>(Int8 m);
inline Int8 notLanes(Int8 m) { return ~m; }
inline Int8 narrowMask(Int64x8 m) { return __builtin_convertvector(m, Int8); }

#pragma GCC diagnostic pop

// ---- Both widths.

constexpr std::uint32_t byteSwap32(std::uint32_t x) { return __builtin_bswap32(x); }

/// The unsigned 32-bit lane types: one value, or eight.
template <typename U>
concept UnsignedLanes = std::same_as<U, std::uint32_t> || std::same_as<U, UInt8>;

/// Reverses the 32 bits of x (bit 0 <-> bit 31), mapping an integer to its base-2 radical
/// inverse: the bytes swapped, then the nibbles, bit pairs and bits within each byte. Eight
/// lanes do it with byte shuffles instead (lanes8.h).
template <UnsignedLanes U>
constexpr U reverseBits32(U x) {
    x = byteSwap32(x);
    x = ((x & 0x0f0f0f0fu) << 4) | ((x & 0xf0f0f0f0u) >> 4);
    x = ((x & 0x33333333u) << 2) | ((x & 0xccccccccu) >> 2);
    x = ((x & 0x55555555u) << 1) | ((x & 0xaaaaaaaau) >> 1);
    return x;
}
/// reverseBits32 of two values. One lane reverses both as one 64-bit word, for the price of
/// one reversal (the two come back swapped: the low word's reversal is the high half).
template <UnsignedLanes U>
struct ReversedPair {
    U first, second;
};
template <UnsignedLanes U>
ReversedPair<U> reverseBits32Pair(U a, U b) {
    return {reverseBits32(a), reverseBits32(b)};
}
template <>
inline ReversedPair<std::uint32_t> reverseBits32Pair(std::uint32_t a, std::uint32_t b) {
    std::uint64_t x = __builtin_bswap64((std::uint64_t(b) << 32) | a);
    x = ((x & 0x0f0f0f0f0f0f0f0fULL) << 4) | ((x & 0xf0f0f0f0f0f0f0f0ULL) >> 4);
    x = ((x & 0x3333333333333333ULL) << 2) | ((x & 0xccccccccccccccccULL) >> 2);
    x = ((x & 0x5555555555555555ULL) << 1) | ((x & 0xaaaaaaaaaaaaaaaaULL) >> 1);
    return {std::uint32_t(x >> 32), std::uint32_t(x)};
}
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"
template <>
inline UInt8 reverseBits32<UInt8>(UInt8 x);
#pragma GCC diagnostic pop

/// v in every lane. v - 0 is v for every float, -0 and NaN included (v + 0 would turn -0 to +0).
template <typename V, typename S>
V splat(S v) {
    return v - V{};
}

/// c ? a : b per lane, for three-component vectors.
template <typename M, typename F>
Vector3<F> select(M c, const Vector3<F>& a, const Vector3<F>& b) {
    return {select(c, a.x, b.x), select(c, a.y, b.y), select(c, a.z, b.z)};
}

/// True (per lane) where the colour is not black: some channel is not 0 (NaN is not 0).
template <typename F>
MaskOf<F> isNotBlack(const Vector3<F>& c) {
    return (c.x != 0.0f) | (c.y != 0.0f) | (c.z != 0.0f);
}

/// A mask with every lane `value`.
template <typename F>
MaskOf<F> maskOf(bool value) {
    if constexpr (std::is_same_v<F, float>) {
        return value;
    } else {
        return splat<MaskOf<F>>(value ? -1 : 0);
    }
}

}  // namespace versor
