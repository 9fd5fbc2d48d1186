// Every piece of shading that one lane and eight lanes share (renderer/math/lanes.h), wrapped
// alike for the test: a piece reads its inputs and writes its outputs as lane values of F, so
// that lane_pieces_test.cpp can run it with one lane (F = float) and with eight (F = Float8, in
// lane_pieces_eight.cpp, compiled for AVX2) on the same numbers and compare the bits. Unsigned
// inputs travel as the bits of a float; masks come out as 1 or 0.
#pragma once

#include <cstdint>
#include <string_view>

#include "renderer/geometry/ray_offset.h"
#include "renderer/integrator/lambert.h"
#include "renderer/integrator/multiple_importance.h"
#include "renderer/integrator/russian_roulette.h"
#include "renderer/integrator/shading_step.h"
#include "renderer/lights/alias_table.h"
#include "renderer/lights/area_light.h"
#include "renderer/math/frame.h"
#include "renderer/math/lane_support.h"
#include "renderer/math/lanes.h"
#include "renderer/sampling/pixel_sampler.h"
#include "renderer/sampling/sobol.h"
#include "renderer/sampling/warp.h"

namespace versor::test {

/// What kind of numbers an input takes, so that every piece sees the edge cases that can
/// reach it and none it is not defined for (a float-to-int conversion of NaN is undefined).
enum class InputKind {
    kAny,        // any float: NaN, infinities, denormals, zeros of both signs, huge, tiny
    kUnit,       // a sampler number in [0, 1), its ends included
    kDirection,  // a component of a unit vector, in [-1, 1], zeros and denormals included
    kPositive,   // a density or scale: 0, denormals, tiny, ordinary, huge, infinity
    kBits,       // any 32-bit pattern (an unsigned input)
};

namespace lane_pieces_detail {

template <typename F>
F maskAsValue(MaskOf<F> m) {
    return select(m, splat<F>(1.0f), F{});
}
template <typename F>
UIntOf<F> bitsIn(F v) {
    return bitsOf(v);
}
template <typename F>
Vector3<F> vec(const F* in) {
    return {in[0], in[1], in[2]};
}
template <typename F>
void put(F* out, const Vector3<F>& v) {
    out[0] = v.x;
    out[1] = v.y;
    out[2] = v.z;
}

// The alias table of five items the test samples, as flat columns (one lane reads entries,
// eight lanes gather them; see the two readers).
inline constexpr float kThreshold[8] = {0.25f, 1.0f, 0.5f, 0.0f, 0.875f, 0, 0, 0};
inline constexpr std::int32_t kAlias[8] = {1, 1, 4, 2, 1, 0, 0, 0};
inline constexpr float kProbability[8] = {0.05f, 0.4f, 0.2f, 0.0f, 0.35f, 0, 0, 0};
inline constexpr double kKeepStretch[8] = {4.0, 1.0, 2.0, 0.0, 1.0 / 0.875, 0, 0, 0};
inline constexpr double kAliasStretch[8] = {1.0 / 0.75, 0.0, 2.0, 1.0, 8.0, 0, 0, 0};

}  // namespace lane_pieces_detail

/// The alias table the aliasTable piece samples, as sampleAliasTable reads it: one lane reads
/// entries, eight lanes gather them (lane_pieces_eight.cpp).
template <typename F>
struct AliasColumns;
template <>
struct AliasColumns<float> {
    static std::int32_t binCount() { return 5; }
    static float threshold(std::int32_t i) { return lane_pieces_detail::kThreshold[i]; }
    static std::int32_t alias(std::int32_t i) { return lane_pieces_detail::kAlias[i]; }
    static double keepStretch(std::int32_t i) { return lane_pieces_detail::kKeepStretch[i]; }
    static double aliasStretch(std::int32_t i) { return lane_pieces_detail::kAliasStretch[i]; }
    static float probability(std::int32_t i) { return lane_pieces_detail::kProbability[i]; }
};

/// The shading step's collaborators for the shadingStep piece, the same for both widths (with
/// the Lambertian BSDF, LambertLanes): one one-sided triangle light, and sampler numbers taken
/// from the inputs.
template <typename F>
Vector3<F> stepAlbedo() {
    return {splat<F>(0.8f), splat<F>(0.5f), splat<F>(0.25f)};
}
template <typename F>
struct StepLight {
    LightSampleLanes<F> sample(const Vector3<F>& p, const Vector3<F>&, const Vector2<F>& u) const {
        const Vector3<F> p0{splat<F>(-0.5f), splat<F>(2.0f), splat<F>(-0.5f)};
        const Vector3<F> p1{splat<F>(0.5f), splat<F>(2.0f), splat<F>(-0.5f)};
        const Vector3<F> p2{splat<F>(0.0f), splat<F>(2.0f), splat<F>(0.5f)};
        const Vector3<F> normal{F{}, splat<F>(-1.0f), F{}};
        const Vector3<F> point = trianglePoint(p0, p1, p2, sampleUniformTriangle(u));
        const AreaLightArrival<F> g = areaLightArrival(normal, splat<F>(2.0f), p, point);
        const F pdf = g.pdf * 0.75f;
        const MaskOf<F> valid = arrivalCarriesLight(g, maskOf<F>(false)) & (pdf > 0.0f);
        return {valid,
                g.wi,
                Vector3<F>{splat<F>(4.0f), splat<F>(3.0f), splat<F>(2.0f)},
                pdf,
                maskOf<F>(false),
                point,
                normal,
                splat<F>(2.0f)};
    }
};
template <typename F>
struct StepSampler {
    const F* u;  // light 2D, direction 2D, roulette 1D
    F value1D(std::uint32_t) const { return u[4]; }
    Vector2<F> point2D(std::uint32_t slot) const {
        return (slot - kFirstPathSlot) % kSlotsPerShadingPoint == kLightSlot ? Vector2<F>{u[0], u[1]}
                                                                             : Vector2<F>{u[2], u[3]};
    }
};

/// Writes `value` where `keep`, 0 elsewhere: what a lane's unused outputs hold is not compared.
template <typename F>
void putWhere(F* out, MaskOf<F> keep, const Vector3<F>& value) {
    lane_pieces_detail::put(out, select(keep, value, Vector3<F>{}));
}

// ---- The pieces, each (name, (kinds of its inputs), number of outputs, body).

#define VERSOR_LANE_PIECES(PIECE)                                                                                      \
    PIECE(reverseBits32, (kBits), 1, { out[0] = floatFromBits(reverseBits32(bitsIn(in[0]))); })                        \
    PIECE(reverseBits32Pair, (kBits, kBits), 2, {                                                                      \
        const auto r = reverseBits32Pair(bitsIn(in[0]), bitsIn(in[1]));                                                \
        out[0] = floatFromBits(r.first);                                                                               \
        out[1] = floatFromBits(r.second);                                                                              \
    })                                                                                                                 \
    PIECE(owenScrambleReversed, (kBits), 1,                                                                            \
          { out[0] = floatFromBits(owenScrambleReversed(bitsIn(in[0]), 0x9e3779b9u)); })                               \
    PIECE(sobol1Reversed, (kBits), 1, { out[0] = floatFromBits(sobol1Reversed(bitsIn(in[0]))); })                      \
    PIECE(sobolIndexPairFromReversed, (kBits), 2, {                                                                    \
        const auto pair = sobolIndexPairFromReversed(bitsIn(in[0]));                                                   \
        out[0] = floatFromBits(pair.index);                                                                            \
        out[1] = floatFromBits(pair.secondReversed);                                                                   \
    })                                                                                                                 \
    PIECE(fixedToUnitFloat, (kBits), 1, { out[0] = fixedToUnitFloat(bitsIn(in[0])); })                                 \
    PIECE(slotValue1D, (kBits), 1, { out[0] = slotValue1D(bitsIn(in[0]), slotSeeds(0x1234567890abcdefULL, 7)); })      \
    PIECE(slotPoint2D, (kBits), 2, {                                                                                   \
        const auto p = slotPoint2D(bitsIn(in[0]), slotSeeds(0xfedcba0987654321ULL, 11));                               \
        out[0] = p.x;                                                                                                  \
        out[1] = p.y;                                                                                                  \
    })                                                                                                                 \
    PIECE(squareRoot, (kAny), 1, { out[0] = squareRoot(in[0]); })                                                      \
    PIECE(minimumMaximum, (kAny, kAny), 2, {                                                                           \
        out[0] = minimum(in[0], in[1]);                                                                                \
        out[1] = maximum(in[0], in[1]);                                                                                \
    })                                                                                                                 \
    PIECE(copySign, (kAny), 1, { out[0] = copySign(1.0f, in[0]); })                                                    \
    PIECE(offsetRayOrigin,                                                                                             \
          (kAny, kAny, kAny, kDirection, kDirection, kDirection, kDirection, kDirection, kDirection, kPositive), 3,    \
          { put(out, offsetRayOrigin(vec(in), vec(in + 3), vec(in + 6), in[9])); })                                    \
    PIECE(shadowRayTarget,                                                                                             \
          (kAny, kAny, kAny, kDirection, kDirection, kDirection, kDirection, kDirection, kDirection, kPositive), 3,    \
          { put(out, shadowRayTarget(vec(in), vec(in + 3), vec(in + 6), in[9])); })                                    \
    PIECE(frame, (kDirection, kDirection, kDirection, kAny, kAny, kAny), 6, {                                          \
        const BasicFrame<F> f = BasicFrame<F>::fromNormal(vec(in));                                                    \
        put(out, f.toLocal(vec(in + 3)));                                                                              \
        put(out + 3, f.toWorld(vec(in + 3)));                                                                          \
    })                                                                                                                 \
    PIECE(sinCosQuarterPi, (kDirection), 2, {                                                                          \
        const auto s = warp_detail::sinCosQuarterPi(in[0] * (kPi / 4.0f));                                             \
        out[0] = s.sin;                                                                                                \
        out[1] = s.cos;                                                                                                \
    })                                                                                                                 \
    PIECE(sampleCosineHemisphere, (kUnit, kUnit), 4, {                                                                 \
        const Vector3<F> w = sampleCosineHemisphere(Vector2<F>{in[0], in[1]});                                         \
        put(out, w);                                                                                                   \
        out[3] = cosineHemispherePdf(w.z);                                                                             \
    })                                                                                                                 \
    PIECE(sampleUniformTriangle, (kUnit, kUnit), 2, {                                                                  \
        const Vector2<F> b = sampleUniformTriangle(Vector2<F>{in[0], in[1]});                                          \
        out[0] = b.x;                                                                                                  \
        out[1] = b.y;                                                                                                  \
    })                                                                                                                 \
    PIECE(lambert, (kDirection, kDirection, kDirection, kDirection, kDirection, kDirection, kUnit, kUnit), 9, {        \
        const Vector3<F> albedo{splat<F>(0.8f), splat<F>(0.5f), splat<F>(0.25f)};                                      \
        put(out, lambertEval(albedo, vec(in), vec(in + 3)));                                                           \
        out[3] = lambertPdf(vec(in), vec(in + 3));                                                                     \
        const LambertSample<F> s = lambertSample(vec(in), Vector2<F>{in[6], in[7]});                                   \
        out[4] = maskAsValue<F>(s.valid);                                                                              \
        put(out + 5, s.wi);                                                                                            \
        out[8] = s.pdf;                                                                                                \
    })                                                                                                                 \
    PIECE(powerHeuristic, (kPositive, kPositive), 1, { out[0] = powerHeuristic(in[0], in[1]); })                       \
    PIECE(rouletteSurvival, (kPositive, kPositive, kPositive), 1, { out[0] = rouletteSurvival(vec(in)); })             \
    PIECE(aliasTable, (kUnit), 3, {                                                                                    \
        const AliasChoice<F> c = sampleAliasTable(AliasColumns<F>{}, in[0]);                                           \
        out[0] = toFloat(c.index);                                                                                     \
        out[1] = c.probability;                                                                                        \
        out[2] = c.remainder;                                                                                          \
    })                                                                                                                 \
    PIECE(areaLightArrival, (kAny, kAny, kAny, kDirection, kDirection, kDirection, kPositive, kAny, kAny, kAny), 7, {  \
        const AreaLightArrival<F> g = areaLightArrival(vec(in + 3), in[6], vec(in), vec(in + 7));                      \
        put(out, g.wi);                                                                                                \
        out[3] = g.distance;                                                                                           \
        out[4] = g.cosLight;                                                                                           \
        out[5] = g.pdf;                                                                                                \
        out[6] = maskAsValue<F>(arrivalCarriesLight(g, maskOf<F>(false)));                                             \
    })                                                                                                                 \
    PIECE(shadingStep,                                                                                                 \
          (kDirection, kDirection, kDirection, kDirection, kDirection, kDirection, kDirection, kDirection, kDirection, \
           kDirection, kDirection, kDirection, kPositive, kUnit, kUnit, kUnit, kUnit, kUnit, kUnit, kUnit, kUnit),     \
          21, {                                                                                                        \
              const ShadingPointLanes<F> point{vec(in), vec(in + 3), vec(in + 6),                                      \
                                               in[12],  vec(in + 9), Vector3<F>{in[13], in[14], in[15]}};              \
              const ShadingStepResult<F> r = shadeSurface(point, LambertLanes<F>{stepAlbedo<F>()}, true,               \
                                                          StepLight<F>{}, StepSampler<F>{in + 16}, 5, 3);              \
              const MaskOf<F> traced = r.shadowRay.traced, continues = r.next.continues;                               \
              out[0] = maskAsValue<F>(traced);                                                                         \
              putWhere(out + 1, traced, r.shadowRay.origin);                                                           \
              putWhere(out + 4, traced, r.shadowRay.direction);                                                        \
              putWhere(out + 7, traced, r.shadowRay.unoccluded);                                                       \
              out[10] = maskAsValue<F>(continues);                                                                     \
              putWhere(out + 11, continues, r.next.origin);                                                            \
              putWhere(out + 14, continues, r.next.direction);                                                         \
              putWhere(out + 17, continues, r.next.throughput);                                                        \
              out[20] = select(continues, r.next.bsdfPdf, F{});                                                        \
          })                                                                                                           \
    PIECE(trianglePoint, (kAny, kAny, kAny, kAny, kAny, kAny, kUnit, kUnit), 3, {                                      \
        const Vector3<F> p0{in[0], in[1], in[2]}, p1{in[3], in[4], in[5]};                                             \
        put(out, trianglePoint(p0, p1, Vector3<F>{in[2], in[0], in[4]}, Vector2<F>{in[6], in[7]}));                    \
    })

// Each piece as a function template over the float lane type.
#define VERSOR_DEFINE_LANE_PIECE(name, kinds, outputs, ...) \
    template <typename F>                                   \
    void piece_##name(const F* in, F* out) {                \
        using namespace lane_pieces_detail;                 \
        __VA_ARGS__                                         \
    }
VERSOR_LANE_PIECES(VERSOR_DEFINE_LANE_PIECE)
#undef VERSOR_DEFINE_LANE_PIECE

/// The most inputs and outputs a piece has.
inline constexpr int kMaxPieceInputs = 21;
inline constexpr int kMaxPieceOutputs = 21;

/// A piece as the test runs it: with one lane, row by row, and with eight lanes, eight rows at
/// once (inputs and outputs lane-major: value i of lane l at [i * 8 + l]).
struct LanePiece {
    std::string_view name;
    int inputs = 0;
    InputKind kinds[kMaxPieceInputs] = {};
    int outputs = 0;
    void (*oneLane)(const float* in, float* out) = nullptr;
    void (*eightLanes)(const float* in, float* out) = nullptr;  // null without eight-lane code
};

#if VERSOR_HAS_EIGHT_LANES
// Each piece with eight lanes (lane_pieces_eight.cpp): inputs and outputs lane-major.
#define VERSOR_DECLARE_EIGHT_LANE_PIECE(name, kinds, outputs, ...) void eight_##name(const float* in, float* out);
VERSOR_LANE_PIECES(VERSOR_DECLARE_EIGHT_LANE_PIECE)
#undef VERSOR_DECLARE_EIGHT_LANE_PIECE
#endif

}  // namespace versor::test
