#include "renderer/core/denormals_flushed_to_zero.h"

#include <gtest/gtest.h>

#include <limits>

namespace versor {
namespace {

// Through volatile, so that the compiler cannot fold the arithmetic at the build's own mode.
float halveTheSmallestNormal() {
    volatile float smallest = std::numeric_limits<float>::min();
    volatile float half = 0.5f;
    return smallest * half;
}

float addZeroTo(float value) {
    volatile float v = value, zero = 0.0f;
    return v + zero;
}

#if defined(__x86_64__) || defined(__i386__)

constexpr unsigned int kFlushBits = _MM_FLUSH_ZERO_MASK | _MM_DENORMALS_ZERO_MASK;

// MXCSR without its sticky exception flags, which any arithmetic (gtest's own too) may raise:
// the flush, rounding and exception-mask bits.
unsigned int mode() { return _mm_getcsr() & ~unsigned(_MM_EXCEPT_MASK); }

// Runs `body` with FTZ and DAZ off, whatever the test runner's thread had, and puts it back.
template <class Body>
void withDenormalsKept(Body body) {
    const unsigned int saved = _mm_getcsr();
    _mm_setcsr(saved & ~kFlushBits);
    body();
    _mm_setcsr(saved);
}

TEST(DenormalsFlushedToZero, FlushesResultsAndInputsWhileItLivesAndRestoresTheModeAfter) {
    withDenormalsKept([] {
        const unsigned int before = mode();
        const float denormal = halveTheSmallestNormal();
        ASSERT_GT(denormal, 0.0f);
        {
            const DenormalsFlushedToZero flushed;
            EXPECT_EQ(mode() & kFlushBits, kFlushBits);
            EXPECT_EQ(halveTheSmallestNormal(), 0.0f);  // FTZ: a denormal result becomes 0
            EXPECT_EQ(addZeroTo(denormal), 0.0f);       // DAZ: a denormal input reads as 0
        }
        EXPECT_EQ(mode(), before);
        EXPECT_EQ(halveTheSmallestNormal(), denormal);
        EXPECT_EQ(addZeroTo(denormal), denormal);
    });
}

TEST(DenormalsFlushedToZero, RestoresTheModeItFoundEvenWhenItWasAlreadyFlushing) {
    withDenormalsKept([] {
        const unsigned int before = mode();
        {
            const DenormalsFlushedToZero outer;
            const unsigned int flushing = mode();
            { const DenormalsFlushedToZero inner; }
            EXPECT_EQ(mode(), flushing);
            EXPECT_EQ(halveTheSmallestNormal(), 0.0f);
        }
        EXPECT_EQ(mode(), before);
    });
}

#else

TEST(DenormalsFlushedToZero, ChangesNothingOffX86) {
    const float denormal = halveTheSmallestNormal();
    const DenormalsFlushedToZero flushed;
    EXPECT_EQ(halveTheSmallestNormal(), denormal);
    EXPECT_EQ(addZeroTo(denormal), denormal);
}

#endif

}  // namespace
}  // namespace versor
