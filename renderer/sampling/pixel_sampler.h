// The renderer's only source of random numbers: an Owen-scrambled, index-shuffled Sobol
// (0,2)-sequence per pair of dimensions, after Burley, "Practical Hash-based Owen Scrambling"
// (JCGT 2020). Every number is a pure function of (seed, frame, pixel x, pixel y, sample index,
// dimension), so an image is bit-identical whatever the thread count or tile order.
#pragma once

#include <cstdint>

#include "renderer/math/lanes.h"
#include "renderer/math/vec2.h"
#include "renderer/sampling/hash.h"
#include "renderer/sampling/sobol.h"

namespace versor {

/// What slot `slot` of the pixel whose key is `pixelKey` draws with, the same for every sample
/// index: the seed of the index shuffle and those of the two coordinates' scrambles. One scalar
/// computation serves every sample of the slot (eight lanes of one pixel and depth share it).
struct SlotSeeds {
    std::uint32_t shuffle, x, y;
};
constexpr SlotSeeds slotSeeds(std::uint64_t pixelKey, std::uint32_t slot) {
    // One SplitMix64 output per slot from the pixel key (of slot + 1, the numbering the sampler
    // has always hashed, so images stay as they were): its halves seed the shuffle and the x
    // scramble, and one multiply of it (high half) the y scramble.
    const std::uint64_t key = mixBits64(pixelKey + (std::uint64_t(slot) + 1) * 0x9e3779b97f4a7c15ULL);
    return {std::uint32_t(key), std::uint32_t(key >> 32), std::uint32_t((key * 0xd6e8feb86659fd93ULL) >> 32)};
}

/// The shuffle of a slot's sample index, nestedUniformScramble(i) =
/// reverse(owenScrambleReversed(reverse(i))), up to its last reversal: it starts from the
/// reversed sample index (`reversedIndex`), which a sampler computes once for all its slots.
template <UnsignedLanes U>
constexpr U shuffledIndexReversed(U reversedIndex, const SlotSeeds& seeds) {
    return owenScrambleReversed(reversedIndex, seeds.shuffle);
}

/// A slot's 1D value: the first coordinate of its point. Dimension 0 is the bit reversal of the
/// index, so its Owen scramble nestedUniformScramble(reverse(j)) reduces to
/// reverse(owenScrambleReversed(j)).
template <UnsignedLanes U>
VERSOR_LANE_INLINE constexpr FloatOfUInt<U> slotValue1D(U reversedIndex, const SlotSeeds& seeds) {
    const U index = reverseBits32(shuffledIndexReversed(reversedIndex, seeds));
    return fixedToUnitFloat(reverseBits32(owenScrambleReversed(index, seeds.x)));
}

/// A slot's 2D point; the second coordinate is scrambled in the reversed domain too. Always
/// inlined: out of line, its calls cost the one-lane path tracer 2% of its instructions on the
/// turntable (5.5 M of 298 M at 64x48, 16 spp).
template <UnsignedLanes U>
VERSOR_LANE_INLINE constexpr Vector2<FloatOfUInt<U>> slotPoint2D(U reversedIndex, const SlotSeeds& seeds) {
    const SobolIndexPair<U> sobol = sobolIndexPairFromReversed(shuffledIndexReversed(reversedIndex, seeds));
    const ReversedPair<U> xy = reverseBits32Pair(owenScrambleReversed(sobol.index, seeds.x),
                                                 owenScrambleReversed(sobol.secondReversed, seeds.y));
    return {fixedToUnitFloat(xy.first), fixedToUnitFloat(xy.second)};
}

/// The slots of one sample of a pixel (U = std::uint32_t) or of eight samples of one pixel
/// (U = UInt8, one sample index a lane), each request at the slot it names: what the shading
/// step (renderer/integrator/shading_step.h) draws its numbers from.
template <UnsignedLanes U>
struct SlotSampler {
    std::uint64_t pixelKey;
    U reversedIndex;  // reverseBits32 of the sample index

    VERSOR_LANE_INLINE constexpr FloatOfUInt<U> value1D(std::uint32_t slot) const {
        return slotValue1D(reversedIndex, slotSeeds(pixelKey, slot));
    }
    VERSOR_LANE_INLINE constexpr Vector2<FloatOfUInt<U>> point2D(std::uint32_t slot) const {
        return slotPoint2D(reversedIndex, slotSeeds(pixelKey, slot));
    }
};

/// The sample points of one (pixel, sample index): a stream of 1D and 2D values in [0, 1).
///
/// Each call to next1D() or next2D() takes the next *dimension slot* (a counter starting at 0).
/// Slot d of every pixel is its own Owen-scrambled Sobol (0,2)-sequence, scrambled and with its
/// sample index shuffled by hashes of (seed, frame, x, y, d):
///  - within one pixel and slot, the first 2^k samples form a (0,k,2)-net (stratified in every
///    elementary-interval shape, so smooth integrands converge faster than N^-1/2);
///  - different slots and different pixels are decorrelated (independent scrambles);
///  - next1D() uses the first component of its slot, so 1D values are stratified too.
///
/// DETERMINISM CONTRACT: the value returned depends on the slot number, so the order in which
/// the integrator requests dimensions is part of the image. Keep it fixed (e.g. pixel jitter,
/// lens, then per bounce a fixed set of requests), and use setDimension() to start each bounce
/// at a fixed slot so that an optional request (such as a light-selection sample that is skipped
/// on some paths) does not shift every later dimension.
///
/// Cheap to construct and trivially copyable; make one per sample. A renderer that takes many
/// samples per pixel hashes the pixel once with pixelKey() and builds each sample's sampler
/// from that key.
class PixelSampler {
public:
    /// The key of pixel (x, y) of `frame` for a render `seed`: every number the pixel's samplers
    /// return is a function of it, the sample index and the slot.
    static constexpr std::uint64_t pixelKey(std::uint64_t seed, std::int32_t frame, std::uint32_t x, std::uint32_t y) {
        const std::uint64_t frameKey = hashCombine(mixBits64(seed), std::uint32_t(frame));
        return hashCombine(frameKey, (std::uint64_t(y) << 32) | x);
    }

    /// The sampler for sample `sampleIndex` of the pixel whose key is `pixelKey`.
    constexpr PixelSampler(std::uint64_t pixelKey, std::uint32_t sampleIndex)
        : m_pixelKey(pixelKey), m_reversedIndex(reverseBits32(sampleIndex)), m_sampleIndex(sampleIndex) {}

    /// The sampler for sample `sampleIndex` of pixel (x, y) of `frame`, for a render `seed`.
    constexpr PixelSampler(std::uint64_t seed, std::int32_t frame, std::uint32_t x, std::uint32_t y,
                           std::uint32_t sampleIndex)
        : PixelSampler(pixelKey(seed, frame, x, y), sampleIndex) {}

    /// A value in [0, 1) from the next dimension slot.
    float next1D() { return slots().value1D(m_dimension++); }

    /// A point in [0, 1)^2 from the next dimension slot.
    Vec2f next2D() { return slots().point2D(m_dimension++); }

    /// This sample's slots, for code that names the slot of each request.
    constexpr SlotSampler<std::uint32_t> slots() const { return {m_pixelKey, m_reversedIndex}; }

    /// The slot the next request will use (the number of requests so far, unless reset).
    std::uint32_t dimension() const { return m_dimension; }

    /// Makes the next request use slot `dimension` (see the determinism contract above).
    void setDimension(std::uint32_t dimension) { m_dimension = dimension; }

    /// The sample index this sampler was made for.
    std::uint32_t sampleIndex() const { return m_sampleIndex; }

private:
    std::uint64_t m_pixelKey;
    std::uint32_t m_reversedIndex;
    std::uint32_t m_sampleIndex;
    std::uint32_t m_dimension = 0;
};

}  // namespace versor
