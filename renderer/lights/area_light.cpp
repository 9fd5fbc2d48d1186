// AreaLight: validation and the power; sampling is in the header.
#include "renderer/lights/area_light.h"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "renderer/core/error.h"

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

}  // namespace versor
