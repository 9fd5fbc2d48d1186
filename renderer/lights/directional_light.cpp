// DirectionalLight: see the header.
#include "renderer/lights/directional_light.h"

#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "renderer/core/error.h"

namespace versor {

DirectionalLight::DirectionalLight(const Vec3f& direction, const Rgb& irradiance) : m_irradiance(irradiance) {
    const Vec3 d(direction);
    const double len = length(d);
    if (!isFinite(direction) || !(len > 0.0))
        throw Error(fmt::format("directional light: direction ({}, {}, {}) must be finite and non-zero", direction.x,
                                direction.y, direction.z));
    if (!isFinite(irradiance) || irradiance.x < 0.0f || irradiance.y < 0.0f || irradiance.z < 0.0f)
        throw Error(fmt::format("directional light: irradiance ({}, {}, {}) must be finite and non-negative",
                                irradiance.x, irradiance.y, irradiance.z));
    m_direction = Vec3f(d / len);
}

double DirectionalLight::power(double sceneRadius) const {
    return std::numbers::pi * sceneRadius * sceneRadius * double(luminance(m_irradiance));
}

std::optional<LightSample> DirectionalLight::sample(const Vec3f& referencePoint, float sceneRadius) const {
    if (isBlack(m_irradiance)) return std::nullopt;
    LightSample s;
    s.wi = -m_direction;
    s.radiance = m_irradiance;
    s.distance = std::numeric_limits<float>::infinity();
    s.pdf = 1.0f;
    s.isDelta = true;
    s.lightPoint = referencePoint + s.wi * (2.0f * sceneRadius);
    return s;
}

}  // namespace versor
