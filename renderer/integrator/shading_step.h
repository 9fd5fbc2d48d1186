// What the path tracer does at a surface a path reaches, written once for one path (F = float)
// and for eight paths in AVX2 lanes (F = Float8): next-event estimation with the power
// heuristic against the BSDF's density, the BSDF sample that continues the path, and Russian
// roulette. PathTracer (path_tracer.cpp) runs it for one path with any material and light; the
// eight-lane kernel (wide_diffuse_shading.cpp) runs it for eight diffuse points lit by area
// lights chosen by power. Both instantiate this same source, so their images agree to the bit.
//
// In lane form a branch is a mask: a lane's value is computed and then kept or dropped. Where
// skipping work matters (no light sample for a purely specular BSDF, no roulette before its
// depth or for paths that ended) the step branches on whether any lane needs it; with one lane
// that is the scalar branch.
//
// The step is a template over its three collaborators, each with a one-lane and an eight-lane
// implementation:
//  - Bsdf: flags() (BsdfFlags, the same for every lane) and from(wo), the BSDF from the point's
//    wo, which has flags(), eval(wi) -> Vector3<F>, pdf(wi) -> F and sample(uLobe, u) ->
//    BsdfSampleLanes<F>; directions local. (What a BSDF needs of wo alone it computes once.)
//  - Lights: sample(referencePoint, receiverNormal, u) -> LightSampleLanes<F>.
// With one lane, the two samples may come as std::optional<BsdfSample> and
// std::optional<LightSample>, which name the fields alike, so Bsdf and LightSampler serve as
// they are: the step reads them where they were returned instead of copying them into lanes
// (the copies cost the turntable 0.5% of its instructions).
//  - Sampler: value1D(slot) -> F and point2D(slot) -> Vector2<F> of the path's sample.
#pragma once

#include <cstdint>
#include <optional>

#include "renderer/geometry/ray_offset.h"
#include "renderer/integrator/bsdf_sample.h"
#include "renderer/integrator/multiple_importance.h"
#include "renderer/integrator/russian_roulette.h"
#include "renderer/integrator/sampler_slots.h"
#include "renderer/math/frame.h"
#include "renderer/math/lanes.h"
#include "renderer/math/vec3.h"

namespace versor {

/// A light sample (LightSample) in lanes.
template <typename F>
struct LightSampleLanes {
    MaskOf<F> valid;  // false: no light sample
    Vector3<F> wi, radiance;
    F pdf;  // selection included
    MaskOf<F> isDelta;
    Vector3<F> lightPoint, lightNormal;
    F lightCoordinateScale;
};

/// Which lanes of a sample hold one, and the sample's fields: a lane structure's own, or with one
/// lane an optional's (only read when it holds a value).
template <typename Sample>
VERSOR_LANE_INLINE auto lanesWithSample(const Sample& sample) {
    return sample.valid;
}
template <typename Sample>
VERSOR_LANE_INLINE bool lanesWithSample(const std::optional<Sample>& sample) {
    return sample.has_value();
}
template <typename Sample>
VERSOR_LANE_INLINE const Sample& fieldsOf(const Sample& sample) {
    return sample;
}
template <typename Sample>
VERSOR_LANE_INLINE const Sample& fieldsOf(const std::optional<Sample>& sample) {
    return *sample;
}

/// A shading point of a path: the hit, the direction back along the ray, the throughput.
template <typename F>
struct ShadingPointLanes {
    Vector3<F> position, geometricNormal, shadingNormal;
    F coordinateScale;  // Hit::coordinateScale
    Vector3<F> wo;
    Vector3<F> throughput;
};

/// The light sample's shadow ray, where `traced`: from `origin` along `direction`, t in
/// [0, kShadowRayTMax]; `unoccluded` is what it adds to the path's radiance if nothing blocks it.
template <typename F>
struct ShadowRayLanes {
    MaskOf<F> traced;
    Vector3<F> origin, direction, unoccluded;
};

/// The path's next ray and state, where `continues`.
template <typename F>
struct ContinuationLanes {
    MaskOf<F> continues;
    Vector3<F> origin, direction, throughput;
    F bsdfPdf;
    MaskOf<F> isDelta;
    /// The normal light sampling used here, for the MIS weight of light the ray finds.
    Vector3<F> lightSide;
};

template <typename F>
struct alignas(kIsVector8<F> ? kEightLaneAlignment : alignof(F)) ShadingStepResult {
    ShadowRayLanes<F> shadowRay;
    ContinuationLanes<F> next;
};

/// The shadow ray's end, as a fraction of the way to its (pushed) target.
inline constexpr float kShadowRayTMax = 1.0f - kShadowRayShortening;

/// A shading point with its sides resolved: the geometric and shading normals on the side
/// the ray arrived from (if two-sided), the shading frame, and wo in it.
template <typename F>
struct OrientedPoint {
    Vector3<F> ng;
    BasicFrame<F> frame;
    Vector3<F> woLocal;
    MaskOf<F> woAbove;  // wo on ng's side
    /// Where non-delta lobes only reflect (see lightSampleRay), light sampling may skip every
    /// light below the horizon of the side wo is on; zero (no side) where one refracts.
    Vector3<F> lightSide;
};

/// `twoSided`: shade the side the ray arrived from (opaque surfaces); glass keeps its normals,
/// since which side is inside decides the direction of refraction.
template <typename F>
VERSOR_LANE_INLINE OrientedPoint<F> orient(const ShadingPointLanes<F>& point, bool twoSided) {
    using Mask = MaskOf<F>;
    const Vector3<F>& wo = point.wo;
    const Mask flip = twoSided ? Mask(dot(wo, point.geometricNormal) < 0.0f) : maskOf<F>(false);
    const Vector3<F> ng = select(flip, -point.geometricNormal, point.geometricNormal);
    const Mask woAbove = dot(wo, ng) > 0.0f;
    // The frame made in place: eight lanes of it are 288 bytes, which a copy would move.
    OrientedPoint<F> at{ng,
                        BasicFrame<F>::fromNormal(select(flip, -point.shadingNormal, point.shadingNormal)),
                        {},
                        woAbove,
                        select(woAbove, ng, -ng)};
    at.woLocal = at.frame.toLocal(wo);
    return at;
}

/// Next-event estimation: one light sample, weighted by the power heuristic against the BSDF's
/// density for the same direction, as a shadow ray for the caller to trace.
template <typename F, typename OneWoBsdf, typename Lights>
VERSOR_LANE_INLINE ShadowRayLanes<F> lightSampleRay(const ShadingPointLanes<F>& point, const OrientedPoint<F>& at,
                                                    const OneWoBsdf& bsdf, const Lights& lights, const Vector2<F>& u) {
    const auto sampled = lights.sample(point.position, at.lightSide, u);
    const MaskOf<F> found = lanesWithSample(sampled);
    if (!anyLane(found)) return {found, {}, {}, {}};
    const auto& light = fieldsOf(sampled);
    const Vector3<F> wiLocal = at.frame.toLocal(light.wi);
    const Vector3<F> f = bsdf.eval(wiLocal);
    // Light must arrive on the geometric side the BSDF reflects to; the shading normal alone
    // would let light leak through thin walls. A refracting BSDF takes light from the far side
    // too, where the shading frame agrees that it is the far side.
    MaskOf<F> onItsSide = (dot(light.wi, at.ng) > 0.0f) == at.woAbove;
    if (bsdf.flags().hasNonDeltaTransmission) onItsSide = onItsSide != (wiLocal.z * at.woLocal.z < 0.0f);
    const MaskOf<F> traced = found & isNotBlack(f) & onItsSide;
    if (!anyLane(traced)) return {traced, {}, {}, {}};
    const Vector3<F> origin = offsetRayOrigin(point.position, at.ng, light.wi, point.coordinateScale);
    const Vector3<F> target =
        shadowRayTarget(light.lightPoint, light.lightNormal, light.wi, light.lightCoordinateScale);
    const F weight = select(light.isDelta, splat<F>(1.0f), powerHeuristic(light.pdf, bsdf.pdf(wiLocal)));
    return {traced, origin, target - origin,
            hadamard(point.throughput, hadamard(f, light.radiance)) * (weight / light.pdf)};
}

/// The BSDF sample that continues the path, then Russian roulette from its start depth on.
template <typename F, typename OneWoBsdf, typename Sampler>
VERSOR_LANE_INLINE ContinuationLanes<F> continuation(const ShadingPointLanes<F>& point, const OrientedPoint<F>& at,
                                                     const OneWoBsdf& bsdf, const Sampler& sampler, std::uint32_t slots,
                                                     int depth, int rouletteStartDepth) {
    const F uLobe = bsdf.flags().usesLobeSample ? sampler.value1D(slots + kLobeSlot) : F{};
    const auto sampled = bsdf.sample(uLobe, sampler.point2D(slots + kDirectionSlot));
    const MaskOf<F> found = lanesWithSample(sampled);
    if (!anyLane(found)) return ContinuationLanes<F>{};  // continues nowhere
    const auto& scattered = fieldsOf(sampled);
    // Not renormalized: the frame is orthonormal and wi unit to a few ulp, and nothing
    // downstream needs more (a square root and a division on every bounce's critical path).
    const Vector3<F> wi = at.frame.toWorld(scattered.wi);
    // A reflection that the shading normal sends below the geometric surface (or a refraction
    // that stays above it) would start inside the object: the path ends.
    const MaskOf<F> staysOnItsSide = ((dot(wi, at.ng) > 0.0f) == at.woAbove) != scattered.isTransmission;
    MaskOf<F> continues = found & isNotBlack(scattered.weight) & staysOnItsSide;
    Vector3<F> throughput = hadamard(point.throughput, scattered.weight);
    if (depth >= rouletteStartDepth && anyLane(continues)) {
        const F u = sampler.value1D(slots + kRouletteSlot);
        const F survive = rouletteSurvival(throughput);
        continues = continues & notLanes(u >= survive);
        throughput *= 1.0f / survive;
    }
    return {continues,
            offsetRayOrigin(point.position, at.ng, wi, point.coordinateScale),
            wi,
            throughput,
            scattered.pdf,
            scattered.isDelta,
            at.lightSide};
}

/// Shades `point`, shading point `depth` of its path (0: the camera ray's hit), with `bsdf`
/// (two-sided unless glass), `lights` and the path's `sampler`.
template <typename F, typename Bsdf, typename Lights, typename Sampler>
VERSOR_LANE_INLINE ShadingStepResult<F> shadeSurface(const ShadingPointLanes<F>& point, const Bsdf& bsdf, bool twoSided,
                                                     const Lights& lights, const Sampler& sampler, int depth,
                                                     int rouletteStartDepth) {
    // This point's sampler slots, each request at its own fixed slot, so that the requests a
    // point skips (no light sample for specular BSDFs, no lobe choice for single-lobe ones, no
    // roulette before its depth) cost nothing and shift nothing.
    const std::uint32_t slots = firstSlotOfShadingPoint(depth);
    OrientedPoint<F> at = orient(point, twoSided);
    if (bsdf.flags().hasNonDeltaTransmission) at.lightSide = Vector3<F>{};
    // This point's two samples are independent: a light sample, whose shadow ray decides what
    // it adds, and a BSDF sample, which continues the path. Both are worked out before the
    // shadow ray is traced (by the caller), so that the processor computes the continuation
    // while the light sample's square roots and divisions are still in flight.
    const auto fromWo = bsdf.from(at.woLocal);
    return {bsdf.flags().hasNonDelta ? lightSampleRay(point, at, fromWo, lights, sampler.point2D(slots + kLightSlot))
                                     : ShadowRayLanes<F>{maskOf<F>(false), {}, {}, {}},
            continuation(point, at, fromWo, sampler, slots, depth, rouletteStartDepth)};
}

}  // namespace versor
