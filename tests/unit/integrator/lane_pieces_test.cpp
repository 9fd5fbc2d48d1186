// Each piece of shading written once for one lane and eight (lane_pieces.h lists them) gives the
// same bits with eight lanes as with one, on the numbers that can reach it: zeros of both signs,
// denormals, NaN and infinities where they can arrive, grazing directions, zero densities and
// ordinary random values, mixed across the lanes. A drift names the piece and the lane's
// inputs, where the whole-frame test (wide_diffuse_shading_test.cpp) can only count pixels.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "renderer/integrator/wide_diffuse_shading.h"
#include "tests/unit/integrator/lane_pieces.h"

namespace versor::test {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kDenormal = 1e-40f;

// The edge cases of each kind of input.
std::vector<float> edgeCases(InputKind kind) {
    switch (kind) {
        case InputKind::kAny:
            return {0.0f,
                    -0.0f,
                    1.0f,
                    -1.0f,
                    0.5f,
                    kDenormal,
                    -kDenormal,
                    std::numeric_limits<float>::min(),
                    1e-30f,
                    1.0f / 32.0f,
                    std::nextafter(1.0f / 32.0f, 0.0f),
                    -1.0f / 32.0f,
                    3e38f,
                    -3e38f,
                    kInf,
                    -kInf,
                    kNaN,
                    -kNaN,
                    1e6f,
                    0x1.fffffep-1f};
        case InputKind::kUnit: return {0.0f, 0x1.fffffep-1f, 0.5f, 0.25f, 0.75f, kDenormal, 0x1p-24f, 1.0f - 0x1p-23f};
        case InputKind::kDirection:
            return {0.0f,        -0.0f,        1.0f,   -1.0f,   kDenormal,      -kDenormal,
                    0.70710677f, -0.70710677f, 1e-20f, -1e-20f, 0x1.fffffep-1f, -0x1.fffffep-1f};
        case InputKind::kPositive: return {0.0f, kDenormal, 1e-30f, 1.0f, 0.5f, 1e20f, 3e38f, kInf, 1e-19f, 2e19f};
        case InputKind::kBits:
            return {std::bit_cast<float>(0u), std::bit_cast<float>(0xffffffffu), std::bit_cast<float>(1u),
                    std::bit_cast<float>(0x80000000u), std::bit_cast<float>(0x7fffffffu)};
    }
    return {};
}

float randomOf(InputKind kind, std::mt19937& random) {
    std::uniform_real_distribution<float> unit(0.0f, 1.0f), symmetric(-1.0f, 1.0f);
    switch (kind) {
        case InputKind::kAny: return symmetric(random) * std::ldexp(1.0f, int(random() % 40) - 20);
        case InputKind::kUnit: return unit(random);
        case InputKind::kDirection: return symmetric(random);
        case InputKind::kPositive: return unit(random) * std::ldexp(1.0f, int(random() % 40) - 20);
        case InputKind::kBits: return std::bit_cast<float>(std::uint32_t(random()));
    }
    return 0.0f;
}

std::string describe(const float* row, int count) {
    std::string text;
    for (int i = 0; i < count; ++i)
        text += fmt::format("{}{} (0x{:08x})", i ? ", " : "", row[i], std::bit_cast<std::uint32_t>(row[i]));
    return text;
}

// The same bits, except that any NaN equals any NaN. Where two NaNs of different signs meet in
// an operation, which one comes out depends on the order the compiler gave a commutative
// operation's operands, which it may choose differently for one lane and eight. Nothing can
// tell such NaNs apart downstream (comparisons, selects and absolute values ignore the sign of
// a NaN) and the film drops every non-finite sample, so no image depends on it.
bool sameBits(float a, float b) {
    return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b) || (std::isnan(a) && std::isnan(b));
}

// The registry: every piece with one lane and, where this build has them, eight.
#if VERSOR_HAS_EIGHT_LANES
#define VERSOR_EIGHT_LANES_OF(name) &eight_##name
#else
#define VERSOR_EIGHT_LANES_OF(name) nullptr
#endif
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

constexpr int kGroups = 1024;  // of eight lanes: 8192 rows per piece

TEST(LanePieces, EightLanesGiveTheBitsOfOneLaneForEveryPiece) {
    if (!wideShadingSupported()) GTEST_SKIP() << "this processor has no AVX2: there are no eight-lane pieces to check";
    for (std::size_t p = 0; p < std::size(kPieces); ++p) {
        const LanePiece& piece = kPieces[p];
        ASSERT_NE(piece.eightLanes, nullptr) << piece.name;
        std::mt19937 random(1234u + unsigned(p));
        std::vector<std::vector<float>> edges;
        for (int i = 0; i < piece.inputs; ++i) edges.push_back(edgeCases(piece.kinds[i]));
        int mismatches = 0;
        for (int group = 0; group < kGroups && mismatches < 5; ++group) {
            float lanesIn[kMaxPieceInputs * 8] = {}, lanesOut[kMaxPieceOutputs * 8] = {};
            float rows[8][kMaxPieceInputs] = {};
            for (int lane = 0; lane < 8; ++lane)
                for (int i = 0; i < piece.inputs; ++i) {
                    // Every edge case of an input meets every one of the next in the first
                    // groups; random mixes of edge cases and ordinary values after them.
                    const std::size_t row = std::size_t(group) * 8 + std::size_t(lane);
                    const std::size_t n = edges[std::size_t(i)].size();
                    const bool structured = row < n * n;
                    const std::size_t index = structured ? (i % 2 == 0 ? row % n : row / n % n) : random() % n;
                    const float value =
                        structured || random() % 2 ? edges[std::size_t(i)][index] : randomOf(piece.kinds[i], random);
                    rows[lane][i] = value;
                    lanesIn[i * 8 + lane] = value;
                }
            piece.eightLanes(lanesIn, lanesOut);
            for (int lane = 0; lane < 8 && mismatches < 5; ++lane) {
                float one[kMaxPieceOutputs] = {};
                piece.oneLane(rows[lane], one);
                for (int o = 0; o < piece.outputs; ++o) {
                    const float eight = lanesOut[o * 8 + lane];
                    if (!sameBits(eight, one[o])) {
                        ADD_FAILURE() << piece.name << ": output " << o << " is " << one[o] << " with one lane, "
                                      << eight << " with eight, for inputs " << describe(rows[lane], piece.inputs);
                        ++mismatches;
                        break;
                    }
                }
            }
        }
    }
}

}  // namespace
}  // namespace versor::test
