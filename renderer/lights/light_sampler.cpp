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

// True if every light is an area light and all lie in one plane facing one way (a rectangle
// lamp): then power (area) is already nearly what local selection would give, and local
// selection would only add its cost. The tolerance is loose on purpose; this only picks a
// strategy, both are unbiased.
bool isOneFlatEmitter(const std::vector<AreaLight>& lights, std::size_t lightCount) {
    if (lights.empty() || lights.size() != lightCount) return false;
    const Vec3f n = lights[0].normal();
    const Vec3f p = lights[0].centroid();
    const float scale = std::sqrt(lights[0].boundingRadiusSquared());
    for (const AreaLight& l : lights) {
        if (dot(l.normal(), n) < 0.9999f) return false;
        if (std::abs(dot(l.centroid() - p, n)) > 1e-3f * scale) return false;
    }
    return true;
}

}  // namespace

LightSampler::LightSampler(const LightSet& lights, const LightSamplerSettings& settings)
    : m_pointLights(lights.pointLights), m_spotLights(lights.spotLights), m_sphereLights(lights.sphereLights),
      m_diskLights(lights.diskLights), m_directionalLights(lights.directionalLights), m_environment(lights.environment),
      m_cameraSeesEnvironment(lights.environmentCameraVisible), m_cameraBackground(lights.cameraBackground),
      m_sceneRadius(checkedSceneRadius(lights.sceneRadius)) {
    std::vector<double> powers;
    m_areaLights.reserve(lights.triangles.size());
    for (const EmissiveTriangle& t : lights.triangles) {
        AreaLight light(t, settings.minSolidAngle);  // validates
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
    for (const SpotLight& l : m_spotLights) powers.push_back(l.power());
    for (const SphereLight& l : m_sphereLights) powers.push_back(l.power());
    for (const DiskLight& l : m_diskLights) powers.push_back(l.power());
    for (const DirectionalLight& l : m_directionalLights) powers.push_back(l.power(m_sceneRadius));
    if (m_environment) powers.push_back(m_environment->power(m_sceneRadius));
    m_lightCount = powers.size();
    if (!powers.empty()) m_selection.emplace(powers);  // throws for 2^32 or more lights
    m_localSelection = m_lightCount > 1 && m_lightCount <= std::min(settings.maxLocalLights, kMaxLocalLights) &&
                       !isOneFlatEmitter(m_areaLights, m_lightCount);
    if (!m_localSelection) return;
    m_bounds.reserve(m_lightCount);
    for (const AreaLight& l : m_areaLights) {
        m_bounds.push_back(LightBounds::area(l));
        m_areaBounds.add(m_bounds.back());
    }
    for (const PointLight& l : m_pointLights) m_bounds.push_back(LightBounds::point(l));
    for (const SpotLight& l : m_spotLights) m_bounds.push_back(LightBounds::spot(l));
    for (const SphereLight& l : m_sphereLights) m_bounds.push_back(LightBounds::sphere(l));
    for (const DiskLight& l : m_diskLights) m_bounds.push_back(LightBounds::disk(l));
    for (const DirectionalLight& l : m_directionalLights) m_bounds.push_back(LightBounds::directional(l));
    if (m_environment) m_bounds.push_back(LightBounds::environment(*m_environment, m_sceneRadius));
}

float LightSampler::selectionProbability(std::size_t lightIndex, const Vec3f& referencePoint,
                                         const Vec3f& normal) const {
    if (lightIndex >= m_lightCount) return 0.0f;
    return probability(lightIndex, referencePoint, normal);
}

float LightSampler::localWeights(const Vec3f& p, const Vec3f& n, float* weights) const {
    // The triangle lights (the first of m_bounds) four at a time, the others one by one; then
    // the sum in index order, as it always was.
    m_areaBounds.importance(p, n, weights);
    for (std::size_t i = m_areaBounds.size(); i < m_bounds.size(); ++i) weights[i] = m_bounds[i].importance(p, n);
    float sum = 0.0f;
    for (std::size_t i = 0; i < m_bounds.size(); ++i) sum += weights[i];
    return sum;
}

std::optional<AliasTable::Sample> LightSampler::chooseLocally(const Vec3f& p, const Vec3f& n, float u) const {
    float weights[kMaxLocalLights];
    const float sum = localWeights(p, n, weights);
    if (!(sum > 0.0f)) return std::nullopt;
    // Inverse CDF over the few weights. Rounding in the running sum can only move the choice
    // between neighbouring lights of positive weight; the last one catches u * sum at the top.
    const float target = piecewise::clampUniform(u) * sum;
    std::size_t chosen = m_bounds.size();
    float before = 0.0f, running = 0.0f;
    for (std::size_t i = 0; i < m_bounds.size(); ++i) {
        if (!(weights[i] > 0.0f)) continue;
        chosen = i;
        before = running;
        running += weights[i];
        if (target < running) break;
    }
    // Where the target fell in the chosen light's share, for sampling the light with it: the
    // loop passed `before` (target >= before exactly), and rounding at the top is clamped.
    const double remainder = (double(target) - double(before)) / double(weights[chosen]);
    return AliasTable::Sample{chosen, weights[chosen] / sum, piecewise::toUnitFloat(remainder)};
}

float LightSampler::localProbability(std::size_t index, const Vec3f& p, const Vec3f& n) const {
    float weights[kMaxLocalLights];
    const float sum = localWeights(p, n, weights);
    return sum > 0.0f ? weights[index] / sum : 0.0f;
}

std::optional<LightSample> LightSampler::sampleOtherLight(std::size_t index, const Vec3f& referencePoint,
                                                          const Vec2f& u2D) const {
    assert(index >= m_areaLights.size());
    index -= m_areaLights.size();
    if (index < m_pointLights.size()) return m_pointLights[index].sample(referencePoint);
    index -= m_pointLights.size();
    if (index < m_spotLights.size()) return m_spotLights[index].sample(referencePoint);
    index -= m_spotLights.size();
    if (index < m_sphereLights.size()) return m_sphereLights[index].sample(referencePoint, u2D);
    index -= m_sphereLights.size();
    if (index < m_diskLights.size()) return m_diskLights[index].sample(referencePoint, u2D);
    index -= m_diskLights.size();
    if (index < m_directionalLights.size())
        return m_directionalLights[index].sample(referencePoint, u2D, m_sceneRadius);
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

float LightSampler::pdfAreaLight(std::uint32_t lightIndex, const Vec3f& referencePoint, const Vec3f& normal,
                                 const Vec3f& lightPoint) const {
    assert(lightIndex < m_areaLights.size());
    const float selection = probability(lightIndex, referencePoint, normal);
    if (selection == 0.0f) return 0.0f;
    return m_areaLights[lightIndex].pdf(referencePoint, lightPoint) * selection;
}

float LightSampler::pdfSphereLight(std::size_t sphereIndex, const Vec3f& referencePoint, const Vec3f& normal) const {
    assert(sphereIndex < m_sphereLights.size());
    const std::size_t index = m_areaLights.size() + m_pointLights.size() + m_spotLights.size() + sphereIndex;
    const float selection = probability(index, referencePoint, normal);
    if (selection == 0.0f) return 0.0f;
    return m_sphereLights[sphereIndex].pdf(referencePoint) * selection;
}

float LightSampler::pdfDiskLight(std::size_t diskIndex, const Vec3f& referencePoint, const Vec3f& normal,
                                 const Vec3f& lightPoint) const {
    assert(diskIndex < m_diskLights.size());
    const std::size_t index =
        m_areaLights.size() + m_pointLights.size() + m_spotLights.size() + m_sphereLights.size() + diskIndex;
    const float selection = probability(index, referencePoint, normal);
    if (selection == 0.0f) return 0.0f;
    return m_diskLights[diskIndex].pdf(referencePoint, lightPoint) * selection;
}

Rgb LightSampler::environmentRadiance(const Vec3f& w) const {
    return m_environment ? m_environment->radiance(w) : Rgb{};
}

float LightSampler::pdfEnvironment(const Vec3f& referencePoint, const Vec3f& normal, const Vec3f& w) const {
    if (!m_environment) return 0.0f;
    const float selection = probability(m_lightCount - 1, referencePoint, normal);
    if (selection == 0.0f) return 0.0f;
    return m_environment->pdf(w) * selection;
}

}  // namespace versor
