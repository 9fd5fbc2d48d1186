// PointLight: see the header.
#include "renderer/lights/point_light.h"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "renderer/core/error.h"

namespace versor {

PointLight::PointLight(const Vec3f& position, const Rgb& intensity) : m_position(position), m_intensity(intensity) {
    if (!isFinite(position))
        throw Error(
            fmt::format("point light: position ({}, {}, {}) is not finite", position.x, position.y, position.z));
    if (!isFinite(intensity) || intensity.x < 0.0f || intensity.y < 0.0f || intensity.z < 0.0f)
        throw Error(fmt::format("point light: intensity ({}, {}, {}) must be finite and non-negative", intensity.x,
                                intensity.y, intensity.z));
}

double PointLight::power() const { return 4.0 * std::numbers::pi * double(luminance(m_intensity)); }

std::optional<LightSample> PointLight::sample(const Vec3f& referencePoint) const {
    return sampleFrom(m_position, m_intensity, referencePoint);
}

std::optional<LightSample> PointLight::sampleFrom(const Vec3f& position, const Rgb& intensity,
                                                  const Vec3f& referencePoint) {
    const Vec3f d = position - referencePoint;
    const float distanceSquared = dot(d, d);
    if (!(distanceSquared > 0.0f) || isBlack(intensity)) return std::nullopt;
    LightSample s;
    s.distance = std::sqrt(distanceSquared);
    s.wi = d / s.distance;
    s.radiance = intensity / distanceSquared;
    s.pdf = 1.0f;
    s.isDelta = true;
    s.lightPoint = position;
    return s;
}

}  // namespace versor
