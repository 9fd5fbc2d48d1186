// The shared pieces run with eight lanes, in AVX2 (each entry point `flatten`ed, as the kernel
// is), and the registry of pieces lane_pieces_test.cpp runs.
#pragma GCC diagnostic ignored "-Wpsabi"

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

namespace {

#define VERSOR_EIGHT_LANE_PIECE(name, kinds, outputs, ...)                                  \
    VERSOR_EIGHT_LANES void eight_##name(const float* in, float* out) {                     \
        Float8 lanesIn[kMaxPieceInputs], lanesOut[kMaxPieceOutputs];                        \
        for (int i = 0; i < kMaxPieceInputs; ++i) lanesIn[i] = lanes8::load(in + 8 * i);    \
        for (int o = 0; o < kMaxPieceOutputs; ++o) lanesOut[o] = Float8{};                  \
        piece_##name<Float8>(lanesIn, lanesOut);                                            \
        for (int o = 0; o < kMaxPieceOutputs; ++o) lanes8::store(out + 8 * o, lanesOut[o]); \
    }
VERSOR_LANE_PIECES(VERSOR_EIGHT_LANE_PIECE)
#undef VERSOR_EIGHT_LANE_PIECE

}  // namespace
#define VERSOR_EIGHT_LANES_OF(name) &eight_##name
#else
#define VERSOR_EIGHT_LANES_OF(name) nullptr
#endif

namespace {

template <typename... Kinds>
constexpr int countOf(Kinds...) {
    return int(sizeof...(Kinds));
}

#define VERSOR_KINDS(...) \
    { __VA_ARGS__ }
#define VERSOR_COUNT(...) countOf(__VA_ARGS__)
#define VERSOR_REGISTER_LANE_PIECE(name, kinds, outputs, ...)    \
    LanePiece{#name,   VERSOR_COUNT kinds,   VERSOR_KINDS kinds, \
              outputs, &piece_##name<float>, VERSOR_EIGHT_LANES_OF(name)},

using enum InputKind;
const LanePiece kPieces[] = {VERSOR_LANE_PIECES(VERSOR_REGISTER_LANE_PIECE)};

}  // namespace

const LanePiece* lanePieces(int& count) {
    count = int(sizeof kPieces / sizeof kPieces[0]);
    return kPieces;
}

}  // namespace versor::test
