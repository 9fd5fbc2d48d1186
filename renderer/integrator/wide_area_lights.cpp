// WideAreaLights: the LightSampler's area lights and alias table, flattened for the kernel; and
// whether this processor runs the kernel. Compiled for the baseline: it runs on any processor.
#include "renderer/integrator/wide_diffuse_shading.h"

#include <algorithm>
#include <limits>

#include "renderer/lights/light_sampler.h"

namespace versor {

bool wideShadingSupported() {
#if VERSOR_HAS_EIGHT_LANES
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2");
#else
    return false;
#endif
}

std::optional<WideAreaLights> WideAreaLights::from(const LightSampler& lights) {
    const AliasTable* selection = lights.powerSelection();
    if (!selection || lights.lightCount() != lights.areaLightCount() ||
        lights.lightCount() > std::size_t(std::numeric_limits<std::int32_t>::max()))
        return std::nullopt;
    const std::span<const AreaLight> areaLights = lights.areaLights();
    if (!std::all_of(areaLights.begin(), areaLights.end(), [](const AreaLight& l) { return l.samplesByAreaOnly(); }))
        return std::nullopt;

    WideAreaLights wide;
    const std::size_t count = areaLights.size();
    wide.m_lightCount = static_cast<std::int32_t>(count);
    // Padding (zeros) past the last light is never selected: chosen indices are below count.
    wide.m_stride = std::max<std::size_t>(count, kMaxLightsInRegisters);
    wide.m_columns.assign(std::size_t(kFieldCount) * wide.m_stride, 0.0f);
    for (std::size_t i = 0; i < count; ++i) {
        const AreaLight& light = areaLights[i];
        const EmissiveTriangle& t = light.triangle();
        const Vec3f& n = light.normal();
        const float values[kFieldCount] = {t.p0.x,
                                           t.p0.y,
                                           t.p0.z,
                                           t.p1.x,
                                           t.p1.y,
                                           t.p1.z,
                                           t.p2.x,
                                           t.p2.y,
                                           t.p2.z,
                                           t.radiance.x,
                                           t.radiance.y,
                                           t.radiance.z,
                                           n.x,
                                           n.y,
                                           n.z,
                                           light.inverseArea(),
                                           t.twoSided ? 1.0f : 0.0f,
                                           light.coordinateScale()};
        for (int field = 0; field < kFieldCount; ++field)
            wide.m_columns[std::size_t(field) * wide.m_stride + i] = values[field];
    }
    wide.m_threshold.assign(wide.m_stride, 0.0f);
    wide.m_probability.assign(wide.m_stride, 0.0f);
    wide.m_alias.assign(wide.m_stride, 0);
    for (std::size_t i = 0; i < selection->size(); ++i) {
        const AliasTable::Bin& bin = selection->bin(i);
        wide.m_threshold[i] = bin.threshold;
        wide.m_alias[i] = static_cast<std::int32_t>(bin.alias);
        wide.m_probability[i] = bin.probability;
        wide.m_keepStretch.push_back(bin.keepStretch);
        wide.m_aliasStretch.push_back(bin.aliasStretch);
    }
    return wide;
}

}  // namespace versor
