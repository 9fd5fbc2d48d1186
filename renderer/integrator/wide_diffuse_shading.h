// Eight diffuse shading points at once, in AVX2 lanes: the path tracer's most common shading
// point (a Lambertian surface lit by area lights that are chosen by power) computed for eight
// paths together instead of one after another. Each lane performs exactly the floating-point
// operations PathTracer::shade performs for one path, in the same order, so its results are
// bit-identical to the scalar ones (tests/unit/integrator/wide_diffuse_shading_test.cpp checks
// this); it is a faster way to compute the same image, never a different image.
//
// The kernel's translation unit is compiled for x86-64 baseline like the rest, its functions
// marked for AVX2 one by one, and only called when the processor has AVX2
// (wideShadingSupported), so the binary still runs on any x86-64.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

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
        kP0X, kP0Y, kP0Z, kP1X, kP1Y, kP1Z, kP2X, kP2Y, kP2Z,  // the vertices
        kRadianceR, kRadianceG, kRadianceB,
        kNormalX, kNormalY, kNormalZ,  // the unit geometric normal
        kInverseArea,
        kTwoSided,  // 1 or 0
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

/// Eight shading points of paths of one pixel, all at the same depth, one per lane, structure
/// of arrays. Lanes beyond the ones in use may hold any (initialized) values: lanes do not
/// mix, whatever a lane holds cannot make the kernel read out of bounds (its light choices
/// come from the sampler alone), and the caller ignores their results.
struct WideShadingPoints {
    float px[kWideLanes], py[kWideLanes], pz[kWideLanes];     // hit position
    float coordinateScale[kWideLanes];                        // Hit::coordinateScale
    float ngx[kWideLanes], ngy[kWideLanes], ngz[kWideLanes];  // unit geometric normal
    float nsx[kWideLanes], nsy[kWideLanes], nsz[kWideLanes];  // unit shading normal
    float wox[kWideLanes], woy[kWideLanes], woz[kWideLanes];  // toward the previous vertex
    float albedoR[kWideLanes], albedoG[kWideLanes], albedoB[kWideLanes];  // the DiffuseBsdf's
    float throughputR[kWideLanes], throughputG[kWideLanes], throughputB[kWideLanes];
    std::uint32_t sampleIndex[kWideLanes];
};

/// What PathTracer::shade computes for each lane.
struct WideShadingResults {
    // The light sample's shadow ray, where hasShadowRay[i] != 0.
    std::int32_t hasShadowRay[kWideLanes];
    float shadowOriginX[kWideLanes], shadowOriginY[kWideLanes], shadowOriginZ[kWideLanes];
    float shadowDirectionX[kWideLanes], shadowDirectionY[kWideLanes], shadowDirectionZ[kWideLanes];
    float shadowTMax[kWideLanes];
    float unoccludedR[kWideLanes], unoccludedG[kWideLanes], unoccludedB[kWideLanes];
    // The path's next ray and state, where continues[i] != 0.
    std::int32_t continues[kWideLanes];
    float originX[kWideLanes], originY[kWideLanes], originZ[kWideLanes];
    float directionX[kWideLanes], directionY[kWideLanes], directionZ[kWideLanes];
    float throughputR[kWideLanes], throughputG[kWideLanes], throughputB[kWideLanes];
    float bsdfPdf[kWideLanes];
    float lightSideX[kWideLanes], lightSideY[kWideLanes], lightSideZ[kWideLanes];
};

/// True if this processor runs the kernel (it has AVX2).
bool wideShadingSupported();

/// Shades eight points of DiffuseBsdf surfaces (not glass) at shading depth `depth` of paths of
/// the pixel whose PixelSampler key is `pixelKey`, with `lights`, as PathTracer::shade does:
/// the light sample with its MIS weight, the cosine-weighted continuation, and Russian roulette
/// from `rouletteStartDepth` on. Only call it if wideShadingSupported().
void shadeDiffuseWide(const WideAreaLights& lights, std::uint64_t pixelKey, int depth, int rouletteStartDepth,
                      const WideShadingPoints& points, WideShadingResults& results);

}  // namespace versor
