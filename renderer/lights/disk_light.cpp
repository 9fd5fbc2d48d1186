// DiskLight: see the header.
#include "renderer/lights/disk_light.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "renderer/core/error.h"
#include "renderer/lights/area_light.h"
#include "renderer/math/frame.h"
#include "renderer/sampling/warp.h"

namespace versor {

DiskLight::DiskLight(const Vec3f& center, const Vec3f& normal, float radius, const Rgb& radiance, bool twoSided,
                     bool cameraVisible)
    : m_center(center), m_radius(radius), m_radiance(radiance), m_twoSided(twoSided), m_cameraVisible(cameraVisible) {
    if (!isFinite(center))
        throw Error(fmt::format("disk light: centre ({}, {}, {}) is not finite", center.x, center.y, center.z));
    const Vec3 n(normal);
    const double len = length(n);
    if (!isFinite(normal) || !(len > 0.0))
        throw Error(fmt::format("disk light: direction ({}, {}, {}) must be finite and non-zero", normal.x, normal.y,
                                normal.z));
    if (!(radius > 0.0f) || !std::isfinite(radius))
        throw Error(fmt::format("disk light: radius {} must be finite and positive", radius));
    if (!isFinite(radiance) || radiance.x < 0.0f || radiance.y < 0.0f || radiance.z < 0.0f)
        throw Error(fmt::format("disk light: radiance ({}, {}, {}) must be finite and non-negative", radiance.x,
                                radiance.y, radiance.z));
    m_normal = Vec3f(n / len);
    const Frame frame = Frame::fromNormal(m_normal);
    m_tangent = frame.tangent;
    m_bitangent = frame.bitangent;
    const double r = radius;
    m_area = float(std::numbers::pi * r * r);
    m_inverseArea = float(1.0 / (std::numbers::pi * r * r));
    m_coordinateScale = std::max({std::abs(center.x), std::abs(center.y), std::abs(center.z)}) + radius;
}

double DiskLight::power() const {
    const double sides = m_twoSided ? 2.0 : 1.0;
    return sides * std::numbers::pi * double(m_area) * double(luminance(m_radiance));
}

float DiskLight::pdf(const Vec3f& referencePoint, const Vec3f& lightPoint) const {
    return areaLightArrival(m_normal, m_inverseArea, referencePoint, lightPoint).pdf;
}

std::optional<LightSample> DiskLight::sample(const Vec3f& referencePoint, const Vec2f& u) const {
    if (isBlack(m_radiance)) return std::nullopt;
    const Vec2f d = sampleUniformDiskConcentric(u) * m_radius;
    const Vec3f p = m_center + m_tangent * d.x + m_bitangent * d.y;
    const AreaLightArrival<float> g = areaLightArrival(m_normal, m_inverseArea, referencePoint, p);
    if (!arrivalCarriesLight(g, m_twoSided)) return std::nullopt;
    LightSample s;
    s.radiance = m_radiance;
    s.wi = g.wi;
    s.distance = g.distance;
    s.pdf = g.pdf;
    s.isDelta = false;
    s.lightPoint = p;
    s.lightNormal = m_normal;
    s.lightCoordinateScale = m_coordinateScale;
    return s;
}

std::optional<Vec3f> DiskLight::intersect(const Vec3f& origin, const Vec3f& direction, float tMax) const {
    const Vec3 n(m_normal), d(direction), o(origin), c(m_center);
    const double approach = dot(d, n);
    // A ray against the normal meets the front; along it, the back, which only a two-sided
    // disc shows.
    if (!(approach < 0.0) && !(m_twoSided && approach > 0.0)) return std::nullopt;
    const double t = dot(c - o, n) / approach;
    if (!(t > 0.0 && t < double(tMax))) return std::nullopt;
    const Vec3 p = o + d * t;
    const double r = m_radius;
    if (!(lengthSquared(p - c) <= r * r)) return std::nullopt;
    return Vec3f(p);
}

}  // namespace versor
