// The floating-point mode the renderer traces in: denormals flushed to zero (MXCSR FTZ and DAZ),
// as Embree recommends for speed. A guard object sets it for its lifetime and then restores the
// thread's previous mode, so that code running before and after on the same thread (a caller's
// own thread runs tiles too) computes as it would without it. The renderer makes one per tile,
// so every tile computes alike whichever thread runs it. On processors other than x86 it does
// nothing: their flush mode is not MXCSR, and no result depends on it for correctness.
#pragma once

#if defined(__x86_64__) || defined(__i386__)
#include <pmmintrin.h>
#include <xmmintrin.h>
#endif

namespace versor {

class DenormalsFlushedToZero {
public:
#if defined(__x86_64__) || defined(__i386__)
    DenormalsFlushedToZero() : m_saved(_mm_getcsr()) {
        _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
        _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
    }
    ~DenormalsFlushedToZero() { _mm_setcsr(m_saved); }
#else
    // User-provided, so that a guard that is only declared is not warned about as unused.
    DenormalsFlushedToZero() {}
    ~DenormalsFlushedToZero() {}
#endif
    DenormalsFlushedToZero(const DenormalsFlushedToZero&) = delete;
    DenormalsFlushedToZero& operator=(const DenormalsFlushedToZero&) = delete;

private:
#if defined(__x86_64__) || defined(__i386__)
    unsigned int m_saved;
#endif
};

}  // namespace versor
