// VERSOR_VECTOR_CLONES before a function of the denoiser's inner loops: GCC compiles it twice,
// for AVX2 and for the portable baseline, and the loader picks the one the processor runs
// (an ifunc), so the portable build is as fast as a native one where it matters. Both clones
// do the same IEEE operations lane by lane (no fused multiply-adds: -ffp-contract=off), so a
// frame denoises to the same bits on any x86-64 processor.
#pragma once

#include "renderer/math/lane_support.h"

#if VERSOR_HAS_EIGHT_LANES && defined(__GNUC__) && !defined(__clang__)
#define VERSOR_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define VERSOR_VECTOR_CLONES
#endif
