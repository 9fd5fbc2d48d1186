// The renderer's only source of random numbers: an Owen-scrambled, index-shuffled Sobol
// (0,2)-sequence per pair of dimensions, after Burley, "Practical Hash-based Owen Scrambling"
// (JCGT 2020). Every number is a pure function of (seed, frame, pixel x, pixel y, sample index,
// dimension), so an image is bit-identical whatever the thread count or tile order.
#pragma once

#include <cstdint>

#include "renderer/math/vec2.h"
#include "renderer/sampling/hash.h"
#include "renderer/sampling/sobol.h"

namespace versor {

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
/// Cheap to construct (one hash of the pixel key) and trivially copyable; make one per sample.
class PixelSampler {
public:
    /// The sampler for sample `sampleIndex` of pixel (x, y) of `frame`, for a render `seed`.
    PixelSampler(std::uint64_t seed, std::int32_t frame, std::uint32_t x, std::uint32_t y,
                 std::uint32_t sampleIndex)
        : m_pixelKey(hashCombine(hashCombine(hashCombine(mixBits64(seed), std::uint32_t(frame)), x), y)),
          m_sampleIndex(sampleIndex) {}

    /// A value in [0, 1) from the next dimension slot.
    float next1D() { return fixedToUnitFloat(nextPoint(false).x); }

    /// A point in [0, 1)^2 from the next dimension slot.
    Vec2f next2D() {
        const SobolPoint p = nextPoint(true);
        return {fixedToUnitFloat(p.x), fixedToUnitFloat(p.y)};
    }

    /// The slot the next request will use (the number of requests so far, unless reset).
    std::uint32_t dimension() const { return m_dimension; }

    /// Makes the next request use slot `dimension` (see the determinism contract above).
    void setDimension(std::uint32_t dimension) { m_dimension = dimension; }

    /// The sample index this sampler was made for.
    std::uint32_t sampleIndex() const { return m_sampleIndex; }

private:
    // One slot's scrambled point: shuffle the index (so slots do not share one sample order),
    // then Owen-scramble each coordinate with its own seed (so slots are independent nets).
    SobolPoint nextPoint(bool needY) {
        const std::uint64_t slotKey = hashCombine(m_pixelKey, m_dimension++);
        const std::uint32_t shuffled = nestedUniformScramble(m_sampleIndex, std::uint32_t(slotKey));
        SobolPoint out;
        // Dimension 0 is the bit reversal of the index, so nestedUniformScramble(reverse(i))
        // reduces to reverse(owenScrambleReversed(i)) and 1D requests skip the Sobol matrix.
        out.x = reverseBits32(owenScrambleReversed(shuffled, std::uint32_t(slotKey >> 32)));
        if (needY) out.y = nestedUniformScramble(sobol02(shuffled).y, std::uint32_t(mixBits64(slotKey)));
        return out;
    }

    std::uint64_t m_pixelKey;
    std::uint32_t m_sampleIndex;
    std::uint32_t m_dimension = 0;
};

}  // namespace versor
