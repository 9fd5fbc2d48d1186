// The eight-lane kernel: shadeSurface (shading_step.h) instantiated for Float8, with the three
// collaborators it needs in eight lanes. Everything here is the lane packing, not the shading:
// reading the lights' columns for eight chosen lights, and the paths' sampler slots for eight
// sample indices. Bit-identity with one lane rests on the same IEEE operations in the same
// order (the project compiles with -ffp-contract=off, so no fused multiply-adds), the same
// comparisons (renderer/math/lanes.h) and the same integer hashing for the sampler.

// This file is compiled with -mavx2 (VERSOR_EIGHT_LANE_OPTIONS): every function in it is AVX2
// code, and it defines nothing but the kernel and eight-lane instantiations, which the test
// eight_lanes.objects_define_only_eight_lane_code holds it to (renderer/math/lanes.h says why).
#include "renderer/integrator/wide_diffuse_shading.h"

#if VERSOR_HAS_EIGHT_LANES

#include "renderer/integrator/lambert.h"
#include "renderer/lights/alias_table.h"
#include "renderer/lights/area_light.h"
#include "renderer/math/lanes8.h"
#include "renderer/sampling/pixel_sampler.h"

namespace versor {

namespace {

// The lights' columns read for eight lights at once: a permutation of one register when a
// column is padded to eight entries (few lights), a gather from memory otherwise.
struct LightColumns {
    const WideAreaLights& lights;

    Float8 at(const float* column, Int8 index) const {
        return lights.inRegisters() ? lanes8::permute(column, index) : lanes8::gather(column, index);
    }
    Float8 at(WideAreaLights::Field field, Int8 index) const { return at(lights.column(field), index); }
    Vector3<Float8> at3(WideAreaLights::Field x, Int8 index) const {
        const auto field = [x](int offset) { return WideAreaLights::Field(int(x) + offset); };
        return {at(x, index), at(field(1), index), at(field(2), index)};
    }

    // The alias table, as sampleAliasTable reads it.
    std::int32_t binCount() const { return lights.lightCount(); }
    Float8 threshold(Int8 bin) const { return at(lights.threshold(), bin); }
    Int8 alias(Int8 bin) const {
        return lights.inRegisters() ? lanes8::permute(lights.alias(), bin) : lanes8::gather(lights.alias(), bin);
    }
    Double8 keepStretch(Int8 bin) const { return lanes8::gather(lights.keepStretch(), bin); }
    Double8 aliasStretch(Int8 bin) const { return lanes8::gather(lights.aliasStretch(), bin); }
    Float8 probability(Int8 index) const { return at(lights.probability(), index); }
};

// LightSampler::sample for lights chosen by power, every one an area light sampled by area.
struct EightLaneLights {
    LightColumns columns;

    LightSampleLanes<Float8> sample(const Vector3<Float8>& referencePoint, const Vector3<Float8>& /*normal*/,
                                    const Vector2<Float8>& u) const {
        using W = WideAreaLights;
        const AliasChoice<Float8> chosen = sampleAliasTable(columns, u.x);
        const Int8 light = chosen.index;
        const Vector3<Float8> point =
            trianglePoint(columns.at3(W::kP0X, light), columns.at3(W::kP1X, light), columns.at3(W::kP2X, light),
                          sampleUniformTriangle(Vector2<Float8>{chosen.remainder, u.y}));
        const Vector3<Float8> normal = columns.at3(W::kNormalX, light);
        const AreaLightArrival<Float8> g =
            areaLightArrival(normal, columns.at(W::kInverseArea, light), referencePoint, point);
        // LightSampler::includeSelection.
        const Float8 pdf = g.pdf * chosen.probability;
        const Int8 valid = arrivalCarriesLight(g, columns.at(W::kTwoSided, light) != 0.0f) & (pdf > 0.0f);
        return {valid, g.wi,   columns.at3(W::kRadianceR, light),     pdf, maskOf<Float8>(false),
                point, normal, columns.at(W::kCoordinateScale, light)};
    }
};

}  // namespace

ShadingStepResult<Float8> shadeDiffuseEightLanes(const WideAreaLights& lights, std::uint64_t pixelKey, int depth,
                                                 int rouletteStartDepth, const DiffusePointLanes& points) {
    return shadeSurface(points.point, LambertLanes<Float8>{points.albedo}, true, EightLaneLights{LightColumns{lights}},
                        SlotSampler<UInt8>{pixelKey, reverseBits32(points.sampleIndex)}, depth, rouletteStartDepth);
}

}  // namespace versor

#endif
