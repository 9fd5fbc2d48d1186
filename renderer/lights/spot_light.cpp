// SpotLight: see the header.
#include "renderer/lights/spot_light.h"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "renderer/core/error.h"
#include "renderer/lights/point_light.h"

namespace versor {

SpotLight::SpotLight(const Vec3f& position, const Vec3f& direction, const Rgb& intensity, float innerAngle,
                     float outerAngle)
    : m_position(position), m_intensity(intensity) {
    if (!isFinite(position))
        throw Error(fmt::format("spot light: position ({}, {}, {}) is not finite", position.x, position.y, position.z));
    const Vec3 d(direction);
    const double len = length(d);
    if (!isFinite(direction) || !(len > 0.0))
        throw Error(fmt::format("spot light: direction ({}, {}, {}) must be finite and non-zero", direction.x,
                                direction.y, direction.z));
    if (!isFinite(intensity) || intensity.x < 0.0f || intensity.y < 0.0f || intensity.z < 0.0f)
        throw Error(fmt::format("spot light: intensity ({}, {}, {}) must be finite and non-negative", intensity.x,
                                intensity.y, intensity.z));
    // pi / 2 rounded to float, as a caller's float(pi / 2) is.
    const float halfPi = std::numbers::pi_v<float> / 2.0f;
    if (!(outerAngle > 0.0f && outerAngle <= halfPi && innerAngle >= 0.0f && innerAngle <= outerAngle))
        throw Error(
            fmt::format("spot light: cone half-angles inner {} and outer {} rad must satisfy 0 <= inner <= "
                        "outer <= pi/2 and outer > 0",
                        innerAngle, outerAngle));
    m_direction = Vec3f(d / len);
    m_cosInner = float(std::cos(double(innerAngle)));
    m_cosOuter = float(std::cos(double(outerAngle)));
}

double SpotLight::power() const {
    const double cosInner = m_cosInner, cosOuter = m_cosOuter;
    const double solidAngle = 2.0 * std::numbers::pi * ((1.0 - cosInner) + (cosInner - cosOuter) / 3.0);
    return double(luminance(m_intensity)) * solidAngle;
}

std::optional<LightSample> SpotLight::sample(const Vec3f& referencePoint) const {
    // A point light masked by its cone.
    std::optional<LightSample> s = PointLight::sampleFrom(m_position, m_intensity, referencePoint);
    if (!s) return std::nullopt;
    const float falloff = spotFalloff(-dot(s->wi, m_direction), m_cosInner, m_cosOuter);
    if (!(falloff > 0.0f)) return std::nullopt;
    s->radiance *= falloff;
    return s;
}

}  // namespace versor
