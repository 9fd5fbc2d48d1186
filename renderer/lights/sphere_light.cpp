// SphereLight: see the header.
#include "renderer/lights/sphere_light.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "renderer/core/error.h"
#include "renderer/math/frame.h"

namespace versor {

SphereLight::SphereLight(const Vec3f& center, float radius, const Rgb& radiance, bool cameraVisible)
    : m_center(center), m_radius(radius), m_radiance(radiance), m_cameraVisible(cameraVisible) {
    if (!isFinite(center))
        throw Error(fmt::format("sphere light: centre ({}, {}, {}) is not finite", center.x, center.y, center.z));
    if (!(radius > 0.0f) || !std::isfinite(radius))
        throw Error(fmt::format("sphere light: radius {} must be finite and positive", radius));
    if (!isFinite(radiance) || radiance.x < 0.0f || radiance.y < 0.0f || radiance.z < 0.0f)
        throw Error(fmt::format("sphere light: radiance ({}, {}, {}) must be finite and non-negative", radiance.x,
                                radiance.y, radiance.z));
    m_coordinateScale = std::max({std::abs(center.x), std::abs(center.y), std::abs(center.z)}) + radius;
}

double SphereLight::power() const {
    const double r = m_radius;
    return std::numbers::pi * (4.0 * std::numbers::pi * r * r) * double(luminance(m_radiance));
}

double SphereLight::oneMinusCosCone(const Vec3f& p) const {
    const Vec3 d = Vec3(m_center) - Vec3(p);
    const double r = m_radius;
    const double sin2 = r * r / dot(d, d);
    if (!(sin2 < 1.0)) return 0.0;  // inside or on the sphere (or p at the centre: inf)
    // 1 - sqrt(1 - s) without the cancellation for a far sphere (s tiny).
    return sin2 / (1.0 + std::sqrt(1.0 - sin2));
}

float SphereLight::pdf(const Vec3f& referencePoint) const {
    const double oneMinusCos = oneMinusCosCone(referencePoint);
    if (!(oneMinusCos > 0.0)) return 0.0f;
    return float(1.0 / (2.0 * std::numbers::pi * oneMinusCos));
}

std::optional<LightSample> SphereLight::sample(const Vec3f& referencePoint, const Vec2f& u) const {
    const double oneMinusCosMax = oneMinusCosCone(referencePoint);
    if (!(oneMinusCosMax > 0.0) || isBlack(m_radiance)) return std::nullopt;
    // pbrt-v4's construction: theta uniform in cos within the cone, then the point of the
    // sphere that direction meets found by the angle alpha at the centre (between the axis
    // back towards the receiver and the point), not by intersecting: that stays exact at the
    // silhouette, where a ray would graze the sphere.
    const Vec3 axis = Vec3(m_center) - Vec3(referencePoint);
    const double distance = length(axis);
    const double sinMax = double(m_radius) / distance;
    const double oneMinusCos = double(u.x) * oneMinusCosMax;
    const double cosTheta = 1.0 - oneMinusCos;
    const double sin2Theta = oneMinusCos * (2.0 - oneMinusCos);
    const double cosAlpha =
        sin2Theta / sinMax + cosTheta * std::sqrt(std::max(0.0, 1.0 - sin2Theta / (sinMax * sinMax)));
    const double sinAlpha = std::sqrt(std::max(0.0, 1.0 - cosAlpha * cosAlpha));
    const double phi = 2.0 * std::numbers::pi * double(u.y);
    // The outward normal at the point: alpha from the direction back to the receiver.
    const Frame frame = Frame::fromNormal(Vec3f(axis / distance));
    const Vec3f local{float(sinAlpha * std::cos(phi)), float(sinAlpha * std::sin(phi)), float(-cosAlpha)};
    const Vec3 normal = normalize(Vec3(frame.toWorld(local)));
    const Vec3 point = Vec3(m_center) + normal * double(m_radius);
    const Vec3 toPoint = point - Vec3(referencePoint);
    const double pointDistance = length(toPoint);
    if (!(pointDistance > 0.0)) return std::nullopt;
    LightSample s;
    s.radiance = m_radiance;
    s.wi = Vec3f(toPoint / pointDistance);
    s.distance = float(pointDistance);
    s.pdf = float(1.0 / (2.0 * std::numbers::pi * oneMinusCosMax));
    s.isDelta = false;
    s.lightPoint = Vec3f(point);
    s.lightNormal = Vec3f(normal);
    s.lightCoordinateScale = m_coordinateScale;
    return s;
}

std::optional<float> SphereLight::intersect(const Vec3f& origin, const Vec3f& direction, float tMax) const {
    // In double, with the discriminant from the ray's closest approach (pbrt-v4's form), which
    // keeps its digits for a small sphere far away.
    const Vec3 f = Vec3(origin) - Vec3(m_center);
    const Vec3 d(direction);
    const double r = m_radius;
    const double c = dot(f, f) - r * r;
    if (!(c > 0.0)) return std::nullopt;  // starts inside or on the sphere
    const double a = dot(d, d);
    const double b = dot(f, d);
    if (!(b < 0.0)) return std::nullopt;  // heading away from the centre: the sphere is behind
    const Vec3 closest = f - d * (b / a);
    const double discriminant = a * (r * r - dot(closest, closest));
    if (!(discriminant >= 0.0)) return std::nullopt;
    // The nearer root, c / q, with q = -b + sqrt(disc) > 0 (no cancellation since b < 0).
    const double t = c / (-b + std::sqrt(discriminant));
    if (!(t > 0.0 && t < double(tMax))) return std::nullopt;
    return float(t);
}

}  // namespace versor
