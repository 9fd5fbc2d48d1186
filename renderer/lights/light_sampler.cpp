// LightSampler: see the header.
#include "renderer/lights/light_sampler.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include <fmt/format.h>

#include "renderer/core/error.h"

namespace versor {
namespace {

std::uint64_t areaKey(std::uint32_t instanceId, std::uint32_t primitiveId) {
    return (std::uint64_t(instanceId) << 32) | primitiveId;
}

float checkedSceneRadius(float r) {
    if (!(r >= 0.0f) || !std::isfinite(r))
        throw Error(fmt::format("light sampler: scene radius {} must be finite and non-negative", r));
    return r > 0.0f ? r : 1.0f;
}

}  // namespace

LightSampler::LightSampler(const LightSet& lights)
    : m_pointLights(lights.pointLights),
      m_directionalLights(lights.directionalLights),
      m_environment(lights.environment),
      m_sceneRadius(checkedSceneRadius(lights.sceneRadius)) {
    std::vector<double> powers;
    m_areaLights.reserve(lights.triangles.size());
    for (const EmissiveTriangle& t : lights.triangles) {
        AreaLight light(t);  // validates
        if (!(light.power() > 0.0)) continue;
        m_areaKeys.push_back({areaKey(t.instanceId, t.primitiveId), std::uint32_t(m_areaLights.size())});
        powers.push_back(light.power());
        m_areaLights.push_back(light);
    }
    std::sort(m_areaKeys.begin(), m_areaKeys.end(), [](const AreaKey& a, const AreaKey& b) { return a.key < b.key; });
    const auto duplicate = std::adjacent_find(m_areaKeys.begin(), m_areaKeys.end(),
                                              [](const AreaKey& a, const AreaKey& b) { return a.key == b.key; });
    if (duplicate != m_areaKeys.end())
        throw Error(fmt::format("light sampler: emissive triangle (instance {}, primitive {}) is given twice",
                                duplicate->key >> 32, duplicate->key & 0xffffffffu));

    for (const PointLight& l : m_pointLights) powers.push_back(l.power());
    for (const DirectionalLight& l : m_directionalLights) powers.push_back(l.power(m_sceneRadius));
    if (m_environment) powers.push_back(m_environment->power(m_sceneRadius));
    m_lightCount = powers.size();
    if (!powers.empty()) m_selection.emplace(powers);  // throws for 2^32 or more lights
}

float LightSampler::selectionProbability(std::size_t lightIndex) const {
    return m_selection ? m_selection->probability(lightIndex) : 0.0f;
}

std::optional<LightSample> LightSampler::sampleOtherLight(std::size_t index, const Vec3f& referencePoint,
                                                          const Vec2f& u2D) const {
    assert(index >= m_areaLights.size());
    index -= m_areaLights.size();
    if (index < m_pointLights.size()) return m_pointLights[index].sample(referencePoint);
    index -= m_pointLights.size();
    if (index < m_directionalLights.size()) return m_directionalLights[index].sample(referencePoint, m_sceneRadius);
    assert(m_environment && index == m_directionalLights.size());
    return m_environment->sample(referencePoint, u2D, m_sceneRadius);
}

std::optional<std::uint32_t> LightSampler::findAreaLight(std::uint32_t instanceId, std::uint32_t primitiveId) const {
    const std::uint64_t key = areaKey(instanceId, primitiveId);
    const auto it = std::lower_bound(m_areaKeys.begin(), m_areaKeys.end(), key,
                                     [](const AreaKey& a, std::uint64_t k) { return a.key < k; });
    if (it == m_areaKeys.end() || it->key != key) return std::nullopt;
    return it->lightIndex;
}

const AreaLight& LightSampler::areaLight(std::uint32_t lightIndex) const {
    assert(lightIndex < m_areaLights.size());
    return m_areaLights[lightIndex];
}

float LightSampler::pdfAreaLight(std::uint32_t lightIndex, const Vec3f& referencePoint, const Vec3f& lightPoint) const {
    assert(lightIndex < m_areaLights.size());
    return m_areaLights[lightIndex].pdf(referencePoint, lightPoint) * m_selection->probability(lightIndex);
}

Rgb LightSampler::environmentRadiance(const Vec3f& w) const {
    return m_environment ? m_environment->radiance(w) : Rgb{};
}

float LightSampler::pdfEnvironment(const Vec3f& w) const {
    if (!m_environment) return 0.0f;
    return m_environment->pdf(w) * m_selection->probability(m_lightCount - 1);
}

}  // namespace versor
