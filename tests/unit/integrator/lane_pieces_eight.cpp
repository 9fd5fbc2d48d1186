// The shared pieces run with eight lanes. Compiled with -mavx2 like the kernel
// (VERSOR_EIGHT_LANE_OPTIONS); lane_pieces_test.cpp calls these only on a processor with AVX2.

#include "tests/unit/integrator/lane_pieces.h"

#include "renderer/math/lanes8.h"

namespace versor::test {

#if VERSOR_HAS_EIGHT_LANES
template <>
struct AliasColumns<Float8> {
    static std::int32_t binCount() { return 5; }
    static Float8 threshold(Int8 i) { return lanes8::gather(lane_pieces_detail::kThreshold, i); }
    static Int8 alias(Int8 i) { return lanes8::gather(lane_pieces_detail::kAlias, i); }
    static Double8 keepStretch(Int8 i) { return lanes8::gather(lane_pieces_detail::kKeepStretch, i); }
    static Double8 aliasStretch(Int8 i) { return lanes8::gather(lane_pieces_detail::kAliasStretch, i); }
    static Float8 probability(Int8 i) { return lanes8::gather(lane_pieces_detail::kProbability, i); }
};

#define VERSOR_EIGHT_LANE_PIECE(name, kinds, outputs, ...)                                  \
    void eight_##name(const float* in, float* out) {                                        \
        Float8 lanesIn[kMaxPieceInputs], lanesOut[kMaxPieceOutputs];                        \
        for (int i = 0; i < kMaxPieceInputs; ++i) lanesIn[i] = lanes8::load(in + 8 * i);    \
        for (int o = 0; o < kMaxPieceOutputs; ++o) lanesOut[o] = Float8{};                  \
        piece_##name<Float8>(lanesIn, lanesOut);                                            \
        for (int o = 0; o < kMaxPieceOutputs; ++o) lanes8::store(out + 8 * o, lanesOut[o]); \
    }
VERSOR_LANE_PIECES(VERSOR_EIGHT_LANE_PIECE)
#undef VERSOR_EIGHT_LANE_PIECE

#endif

}  // namespace versor::test
