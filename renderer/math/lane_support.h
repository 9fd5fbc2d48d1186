// Whether this build has eight-lane code: on x86-64 with its intrinsics, unless the build asks
// for one lane only (-DVERSOR_ONE_LANE_ONLY=ON, which CI uses to stand in for a processor
// without them). Without it every path is computed with one lane, through the same source.
#pragma once

#if defined(__x86_64__) && __has_include(<immintrin.h>) && !defined(VERSOR_ONE_LANE_ONLY)
#define VERSOR_HAS_EIGHT_LANES 1
#else
#define VERSOR_HAS_EIGHT_LANES 0
#endif
