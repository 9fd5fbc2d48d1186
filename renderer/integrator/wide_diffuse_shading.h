// Eight diffuse shading points at once, in AVX2 lanes: the path tracer's most common shading
// point (a Lambertian surface lit by area lights that are chosen by power) computed for eight
// paths together instead of one after another, by the same source as one path's
// (shading_step.h), so its results are bit-identical to the scalar ones; it is a faster way to
// compute the same image, never a different image (tests/unit/integrator/
// wide_diffuse_shading_test.cpp checks whole frames, tests/unit/integrator/lane_pieces_test.cpp each
// shared piece).
//
// The kernel's translation unit is compiled for x86-64 baseline like the rest, its entry point
// marked for AVX2 (renderer/math/lanes8.h), and only called when the processor has AVX2
// (wideShadingSupported), so the binary still runs on any x86-64. Without x86 intrinsics there
// is no kernel and every point is shaded with one lane.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "renderer/integrator/shading_step.h"
#include "renderer/math/lane_support.h"
#include "renderer/math/lanes.h"

namespace versor {

class LightSampler;

inline constexpr int kWideLanes = 8;

/// The area lights of a LightSampler in columns the kernel gathers from, when its light sample
/// is one the kernel reproduces: selection by power (an alias table) among area lights only,
/// every one sampled by area. Built once per frame.
class WideAreaLights {
public:
    /// The lights of `lights`, or nullopt if the kernel cannot sample them as lights.sample()
    /// does (local selection, point, directional or environment lights, solid-angle sampling,
    /// no lights).
    static std::optional<WideAreaLights> from(const LightSampler& lights);

    /// The per-light values the kernel reads, each a column over the lights.
    enum Field : int {
        kP0X,
        kP0Y,
        kP0Z,
        kP1X,
        kP1Y,
        kP1Z,
        kP2X,
        kP2Y,
        kP2Z,  // the vertices
        kRadianceR,
        kRadianceG,
        kRadianceB,
        kNormalX,
        kNormalY,
        kNormalZ,  // the unit geometric normal
        kInverseArea,
        kTwoSided,         // 1 or 0
        kCoordinateScale,  // AreaLight::coordinateScale
        kFieldCount
    };
    /// Field `field` of every light, indexed by light (and alias-table bin: one per light).
    const float* column(Field field) const { return &m_columns[std::size_t(field) * m_stride]; }
    /// The alias table's bins, indexed by bin.
    const float* threshold() const { return m_threshold.data(); }
    const std::int32_t* alias() const { return m_alias.data(); }
    const float* probability() const { return m_probability.data(); }
    const double* keepStretch() const { return m_keepStretch.data(); }
    const double* aliasStretch() const { return m_aliasStretch.data(); }
    std::int32_t lightCount() const { return m_lightCount; }

    /// Up to this many lights, every column is padded to eight entries: one register, which
    /// a lane-wise permutation reads faster than a gather from memory.
    static constexpr std::int32_t kMaxLightsInRegisters = 8;
    bool inRegisters() const { return m_lightCount <= kMaxLightsInRegisters; }

private:
    std::int32_t m_lightCount = 0;
    std::size_t m_stride = 0;  // entries per column: the light count, at least 8
    std::vector<float> m_columns;
    std::vector<float> m_threshold, m_probability;
    std::vector<std::int32_t> m_alias;
    std::vector<double> m_keepStretch, m_aliasStretch;
};

/// Eight shading points of DiffuseBsdf surfaces of paths of one pixel, all at the same depth,
/// one per lane. Lanes beyond the ones in use may hold any (initialized) values: lanes do not
/// mix, whatever a lane holds cannot make the kernel read out of bounds (its light choices
/// come from the sampler alone), and the caller ignores their results.
struct alignas(kEightLaneAlignment) DiffusePointLanes {
    ShadingPointLanes<Float8> point;
    Vector3<Float8> albedo;  // the DiffuseBsdf's
    UInt8 sampleIndex;       // of each lane's path (its PixelSampler's)
};

// Laid out alike with and without AVX (see Float8).
static_assert(sizeof(DiffusePointLanes) % kEightLaneAlignment == 0);
static_assert(sizeof(ShadingStepResult<Float8>) % kEightLaneAlignment == 0 &&
              alignof(ShadingStepResult<Float8>) == kEightLaneAlignment);

/// True if this processor runs the kernel (it has AVX2).
bool wideShadingSupported();

#if VERSOR_HAS_EIGHT_LANES
/// Shades eight diffuse points at shading depth `depth` of paths of the pixel whose
/// PixelSampler key is `pixelKey`, with `lights`: shadeSurface (shading_step.h) with the
/// Lambertian BSDF, the lights by power and the paths' samplers, in eight lanes. Only call it if
/// wideShadingSupported().
ShadingStepResult<Float8> shadeDiffuseEightLanes(const WideAreaLights& lights, std::uint64_t pixelKey, int depth,
                                                 int rouletteStartDepth, const DiffusePointLanes& points);
#endif

}  // namespace versor
