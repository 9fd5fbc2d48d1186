// AreaLight: see the header. The pdf of sample() and pdf() come from one function so that the
// two MIS strategies see the same density for the same direction, to the bit.
#include "renderer/lights/area_light.h"

#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "renderer/core/error.h"
#include "renderer/sampling/warp.h"

namespace versor {

AreaLight::AreaLight(const EmissiveTriangle& t) : m_triangle(t) {
    const auto where = [&] {
        return fmt::format("emissive triangle (instance {}, primitive {})", t.instanceId, t.primitiveId);
    };
    if (!isFinite(t.p0) || !isFinite(t.p1) || !isFinite(t.p2))
        throw Error(fmt::format("{}: a vertex is not finite: ({}, {}, {}), ({}, {}, {}), ({}, {}, {})", where(), t.p0.x,
                                t.p0.y, t.p0.z, t.p1.x, t.p1.y, t.p1.z, t.p2.x, t.p2.y, t.p2.z));
    const Rgb& l = t.radiance;
    if (!isFinite(l) || l.x < 0.0f || l.y < 0.0f || l.z < 0.0f)
        throw Error(fmt::format("{}: radiance ({}, {}, {}) must be finite and non-negative", where(), l.x, l.y, l.z));
    // In double: for a long thin triangle the float cross product loses most of its digits.
    const Vec3 c = cross(Vec3(t.p1) - Vec3(t.p0), Vec3(t.p2) - Vec3(t.p0));
    const double twiceArea = length(c);
    if (twiceArea > 0.0 && std::isfinite(twiceArea)) {
        m_normal = Vec3f(c / twiceArea);
        m_area = float(0.5 * twiceArea);
        m_inverseArea = float(2.0 / twiceArea);
    }
}

double AreaLight::power() const {
    const double sides = m_triangle.twoSided ? 2.0 : 1.0;
    return sides * std::numbers::pi * double(m_area) * double(luminance(m_triangle.radiance));
}

Rgb AreaLight::emitted(const Vec3f& w) const {
    if (m_triangle.twoSided || dot(m_normal, w) > 0.0f) return m_triangle.radiance;
    return {};
}

AreaLight::Geometry AreaLight::geometry(const Vec3f& referencePoint, const Vec3f& lightPoint) const {
    Geometry g;
    const Vec3f d = lightPoint - referencePoint;
    const float distanceSquared = dot(d, d);
    if (!(distanceSquared > 0.0f)) return g;
    g.distance = std::sqrt(distanceSquared);
    g.wi = d / g.distance;
    g.cosLight = -dot(m_normal, g.wi);
    // p_omega = p_area * d^2 / |cos theta_light|, the Jacobian from area to solid angle.
    const float pdf = m_inverseArea * distanceSquared / std::abs(g.cosLight);
    // Edge-on (cos = 0) or overflowing distances give inf or NaN: no finite density there.
    g.pdf = pdf < std::numeric_limits<float>::infinity() ? pdf : 0.0f;
    return g;
}

std::optional<LightSample> AreaLight::sample(const Vec3f& referencePoint, const Vec2f& u) const {
    const Vec2f b = sampleUniformTriangle(u);
    const EmissiveTriangle& t = m_triangle;
    const Vec3f p = t.p0 * b.x + t.p1 * b.y + t.p2 * (1.0f - b.x - b.y);
    const Geometry g = geometry(referencePoint, p);
    if (g.pdf == 0.0f) return std::nullopt;
    if (!t.twoSided && !(g.cosLight > 0.0f)) return std::nullopt;
    LightSample s;
    s.radiance = t.radiance;
    s.wi = g.wi;
    s.distance = g.distance;
    s.pdf = g.pdf;
    s.isDelta = false;
    s.lightPoint = p;
    return s;
}

float AreaLight::pdf(const Vec3f& referencePoint, const Vec3f& lightPoint) const {
    return geometry(referencePoint, lightPoint).pdf;
}

}  // namespace versor
