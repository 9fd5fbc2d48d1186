// EnvironmentLight: see the header. Sampling reports the radiance and pdf of the *lookup* of
// the sampled direction, so sample() and pdf()/radiance() are one function of direction: MIS
// weights sum to exactly one even where float rounding moves a sample across a pixel edge.
#include "renderer/lights/environment_light.h"

#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "renderer/core/error.h"
#include "renderer/sampling/warp.h"

namespace versor {
namespace {

constexpr double kRotationTolerance = 1e-5;

void checkRotation(const Mat3& m) {
    const Mat3 shouldBeIdentity = transpose(m) * m;
    bool ok = determinant(m) > 0.0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            ok = ok && std::abs(shouldBeIdentity(i, j) - (i == j ? 1.0 : 0.0)) <= kRotationTolerance;
    if (!ok)
        throw MathError(
            fmt::format("environment rotation: worldFromEnvironment [[{}, {}, {}], [{}, {}, {}], [{}, {}, "
                        "{}]] is not a rotation (orthonormal with determinant +1)",
                        m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2)));
}

}  // namespace

EnvironmentLight::EnvironmentLight(const Rgb& radiance) : m_constant(radiance) {
    if (!isFinite(radiance) || radiance.x < 0.0f || radiance.y < 0.0f || radiance.z < 0.0f)
        throw Error(fmt::format("environment: radiance ({}, {}, {}) must be finite and non-negative", radiance.x,
                                radiance.y, radiance.z));
}

EnvironmentLight::EnvironmentLight(std::shared_ptr<const EnvironmentMap> map, const Mat3& worldFromEnvironment)
    : m_map(std::move(map)), m_worldFromEnvironment(worldFromEnvironment) {
    if (!m_map) throw Error("environment: no image given (null EnvironmentMap)");
    checkRotation(worldFromEnvironment);
    // The inverse of a rotation is its transpose; the tolerance above bounds the difference.
    m_environmentFromWorld = transpose(worldFromEnvironment);
}

EnvironmentMap::Lookup EnvironmentLight::lookup(const Vec3f& w) const {
    if (!m_map) return {m_constant, uniformSpherePdf()};
    return m_map->lookup(m_environmentFromWorld * Vec3(w));
}

Rgb EnvironmentLight::radiance(const Vec3f& w) const { return lookup(w).radiance; }

float EnvironmentLight::pdf(const Vec3f& w) const { return lookup(w).pdf; }

std::optional<LightSample> EnvironmentLight::sample(const Vec3f& referencePoint, const Vec2f& u,
                                                    float sceneRadius) const {
    Vec3f wi;
    if (m_map) {
        const Vec2f uv = m_map->sampleUv(u);
        wi = Vec3f(normalize(m_worldFromEnvironment * EnvironmentMap::uvToDirection(Vec2(uv.x, uv.y))));
    } else {
        wi = sampleUniformSphere(u);
    }
    const EnvironmentMap::Lookup l = lookup(wi);
    if (l.pdf == 0.0f || isBlack(l.radiance)) return std::nullopt;
    LightSample s;
    s.radiance = l.radiance;
    s.wi = wi;
    s.distance = std::numeric_limits<float>::infinity();
    s.pdf = l.pdf;
    s.isDelta = false;
    s.lightPoint = referencePoint + wi * (2.0f * sceneRadius);
    return s;
}

double EnvironmentLight::power(double sceneRadius) const {
    const double integral =
        m_map ? m_map->integratedLuminance() : 4.0 * std::numbers::pi * double(luminance(m_constant));
    return std::numbers::pi * sceneRadius * sceneRadius * integral;
}

}  // namespace versor
