// DirectionalLight: see the header.
#include "renderer/lights/directional_light.h"

#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "renderer/core/error.h"
#include "renderer/math/frame.h"

namespace versor {

DirectionalLight::DirectionalLight(const Vec3f& direction, const Rgb& irradiance, float angularDiameter)
    : m_irradiance(irradiance) {
    const Vec3 d(direction);
    const double len = length(d);
    if (!isFinite(direction) || !(len > 0.0))
        throw Error(fmt::format("directional light: direction ({}, {}, {}) must be finite and non-zero", direction.x,
                                direction.y, direction.z));
    if (!isFinite(irradiance) || irradiance.x < 0.0f || irradiance.y < 0.0f || irradiance.z < 0.0f)
        throw Error(fmt::format("directional light: irradiance ({}, {}, {}) must be finite and non-negative",
                                irradiance.x, irradiance.y, irradiance.z));
    if (!(angularDiameter >= 0.0f && angularDiameter <= std::numbers::pi_v<float>))
        throw Error(fmt::format("directional light: angular diameter {} rad must be in [0, pi]", angularDiameter));
    m_direction = Vec3f(d / len);
    if (angularDiameter == 0.0f) return;
    // In double, and 1 - cos theta as 2 sin^2(theta / 2): for the sun cos theta is 1 - 1.1e-5,
    // which float holds to a few digits only.
    const double halfAngle = 0.5 * double(angularDiameter);
    const double oneMinusCos = 2.0 * std::sin(0.5 * halfAngle) * std::sin(0.5 * halfAngle);
    const double sinSquared = oneMinusCos * (2.0 - oneMinusCos);
    m_oneMinusCosHalfAngle = float(oneMinusCos);
    m_discPdf = float(1.0 / (2.0 * std::numbers::pi * oneMinusCos));
    m_discRadiance = Rgb(Vec3(irradiance) / (std::numbers::pi * sinSquared));
}

double DirectionalLight::power(double sceneRadius) const {
    return std::numbers::pi * sceneRadius * sceneRadius * double(luminance(m_irradiance));
}

std::optional<LightSample> DirectionalLight::sample(const Vec3f& referencePoint, const Vec2f& u,
                                                    float sceneRadius) const {
    if (isBlack(m_irradiance)) return std::nullopt;
    LightSample s;
    if (hasDisc()) {
        // Uniform in solid angle: 1 - cos is uniform in [0, 1 - cos theta]; the sine from it,
        // sqrt(t (2 - t)), keeps its precision where cos is close to 1.
        const float t = u.x * m_oneMinusCosHalfAngle;
        const float sinTheta = std::sqrt(std::max(0.0f, t * (2.0f - t)));
        const float phi = 2.0f * std::numbers::pi_v<float> * u.y;
        const Frame frame = Frame::fromNormal(-m_direction);
        s.wi = normalize(frame.toWorld({sinTheta * std::cos(phi), sinTheta * std::sin(phi), 1.0f - t}));
        s.radiance = m_discRadiance;
        s.pdf = m_discPdf;
    } else {
        s.wi = -m_direction;
        s.radiance = m_irradiance;
        s.pdf = 1.0f;
    }
    s.distance = std::numeric_limits<float>::infinity();
    s.isDelta = true;
    s.lightPoint = referencePoint + s.wi * (2.0f * sceneRadius);
    return s;
}

float DirectionalLight::pdf(const Vec3f& w) const {
    if (!hasDisc()) return 0.0f;
    // 1 - cos of the angle to the centre, from the chord: |w - c|^2 = 2 (1 - cos), precise
    // near the centre where 1 - dot(w, c) cancels.
    const Vec3f chord = w + m_direction;
    return 0.5f * dot(chord, chord) <= m_oneMinusCosHalfAngle ? m_discPdf : 0.0f;
}

}  // namespace versor
