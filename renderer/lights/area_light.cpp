// AreaLight: validation, the power and the choice of sampling; sampling is in the header.
#include "renderer/lights/area_light.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "renderer/core/error.h"

namespace versor {

AreaLight::AreaLight(const EmissiveTriangle& t, float minSolidAngle) : m_triangle(t), m_minSolidAngle(minSolidAngle) {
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
    m_centroid = Vec3f((Vec3(t.p0) + Vec3(t.p1) + Vec3(t.p2)) / 3.0);
    // Rounded up a little, so the float sphere still contains the float vertices.
    const double r2 =
        std::max({lengthSquared(Vec3(t.p0) - Vec3(m_centroid)), lengthSquared(Vec3(t.p1) - Vec3(m_centroid)),
                  lengthSquared(Vec3(t.p2) - Vec3(m_centroid))});
    m_boundingRadiusSquared = float(r2 * (1.0 + 1e-5));
    const auto maxNorm = [](const Vec3f& p) { return std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}); };
    m_coordinateScale = std::max({maxNorm(t.p0), maxNorm(t.p1), maxNorm(t.p2)});
}

float AreaLight::enabledSolidAngleDensity(const Vec3f& referencePoint) const {
    // Two cheap upper bounds skip the exact solid angle wherever the triangle is certainly too
    // small: Omega = integral of h / d^3 dA <= area / h^2 (h the distance to the plane, d >= h),
    // and the bounding sphere's cone, 2 pi (1 - cos theta) <= 2 pi r^2 / d^2.
    const Vec3f d = m_centroid - referencePoint;
    const float h = dot(d, m_normal);
    if (m_area < m_minSolidAngle * (h * h)) return 0.0f;
    if (2.0f * std::numbers::pi_v<float> * m_boundingRadiusSquared < m_minSolidAngle * dot(d, d)) return 0.0f;
    const EmissiveTriangle& t = m_triangle;
    const double omega = sphericalTriangleSolidAngle(referencePoint, t.p0, t.p1, t.p2);
    if (!(omega >= double(m_minSolidAngle) && omega <= double(kMaxSolidAngle))) return 0.0f;
    return float(1.0 / omega);
}

double AreaLight::power() const {
    const double sides = m_triangle.twoSided ? 2.0 : 1.0;
    return sides * std::numbers::pi * double(m_area) * double(luminance(m_triangle.radiance));
}

Rgb AreaLight::emitted(const Vec3f& w) const {
    if (m_triangle.twoSided || dot(m_normal, w) > 0.0f) return m_triangle.radiance;
    return {};
}

}  // namespace versor
