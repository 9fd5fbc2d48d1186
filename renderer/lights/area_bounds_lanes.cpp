// AreaBoundsLanes: see the header. Every line below mirrors one of LightBounds::importance's
// (light_bounds.cpp), in the same order of operations; a change there must be made here too,
// and LightBoundsLanes.* checks that the two agree to the bit.
#include "renderer/lights/area_bounds_lanes.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace versor {
namespace {

using Float4 = AreaBoundsLanes::Float4;
using Mask4 = AreaBoundsLanes::Mask4;

Float4 splat(float v) { return Float4{v, v, v, v}; }

Float4 squareRoot(Float4 v) {
#if defined(__SSE__)
    return __builtin_ia32_sqrtps(v);
#else
    for (int i = 0; i < 4; ++i) v[i] = std::sqrt(v[i]);
    return v;
#endif
}

Float4 absolute(Float4 v) { return Float4(Mask4(v) & 0x7fffffff); }

// std::max(a, b) and std::min(a, b) as the scalar code calls them: (a < b) ? b : a and
// (b < a) ? b : a, NaN operands included.
Float4 maxOf(Float4 a, Float4 b) { return a < b ? b : a; }
Float4 minOf(Float4 a, Float4 b) { return b < a ? b : a; }

// light_bounds.cpp's cosineBound and capped.
Float4 cosineBound(Float4 cosTheta, Float4 cosBound, Float4 sinBound) {
    const Float4 sinTheta = squareRoot(maxOf(splat(0.0f), splat(1.0f) - cosTheta * cosTheta));
    const Float4 bound = maxOf(splat(LightBounds::kMinCosineBound), cosTheta * cosBound + sinTheta * sinBound);
    return cosTheta >= cosBound ? splat(1.0f) : bound;
}
Float4 capped(Float4 importance) { return minOf(importance, splat(LightBounds::kMaxImportance)); }

}  // namespace

void AreaBoundsLanes::setLane(Group& g, int lane, const LightBounds& light) {
    g.centerX[lane] = light.m_center.x;
    g.centerY[lane] = light.m_center.y;
    g.centerZ[lane] = light.m_center.z;
    g.directionX[lane] = light.m_direction.x;
    g.directionY[lane] = light.m_direction.y;
    g.directionZ[lane] = light.m_direction.z;
    g.p0X[lane] = light.m_p0.x;
    g.p0Y[lane] = light.m_p0.y;
    g.p0Z[lane] = light.m_p0.z;
    g.p1X[lane] = light.m_p1.x;
    g.p1Y[lane] = light.m_p1.y;
    g.p1Z[lane] = light.m_p1.z;
    g.p2X[lane] = light.m_p2.x;
    g.p2Y[lane] = light.m_p2.y;
    g.p2Z[lane] = light.m_p2.z;
    g.radiusSquared[lane] = light.m_radiusSquared;
    g.scale[lane] = light.m_scale;
    g.twoSided[lane] = light.m_twoSided ? -1 : 0;
}

void AreaBoundsLanes::add(const LightBounds& areaLight) {
    assert(areaLight.m_kind == LightBounds::Kind::Area);
    const int lane = static_cast<int>(m_count % 4);
    if (lane == 0) {
        // A new group, every lane this light until others take theirs: spare lanes compute
        // finite values that nobody reads.
        m_groups.emplace_back();
        for (int i = 0; i < 4; ++i) setLane(m_groups.back(), i, areaLight);
    } else {
        setLane(m_groups.back(), lane, areaLight);
    }
    ++m_count;
}

void AreaBoundsLanes::importance(const Vec3f& p, const Vec3f& n, float* out) const {
    const bool hasNormal = !(n.x == 0.0f && n.y == 0.0f && n.z == 0.0f);
    const Float4 px = splat(p.x), py = splat(p.y), pz = splat(p.z);
    const Float4 nx = splat(n.x), ny = splat(n.y), nz = splat(n.z);
    for (std::size_t group = 0; group < m_groups.size(); ++group) {
        const Group& g = m_groups[group];
        // Exact: a one-sided light shows its back to receivers behind or in its plane, and a
        // triangle whose vertices are all on or below the horizon is entirely below it.
        Mask4 seen =
            g.twoSided |
            Mask4((px - g.p0X) * g.directionX + (py - g.p0Y) * g.directionY + (pz - g.p0Z) * g.directionZ > 0.0f);
        if (hasNormal)
            seen &= Mask4(((g.p0X - px) * nx + (g.p0Y - py) * ny + (g.p0Z - pz) * nz > 0.0f) |
                          ((g.p1X - px) * nx + (g.p1Y - py) * ny + (g.p1Z - pz) * nz > 0.0f) |
                          ((g.p2X - px) * nx + (g.p2Y - py) * ny + (g.p2Z - pz) * nz > 0.0f));
        // LightBounds::boundedImportance.
        const Float4 dx = g.centerX - px, dy = g.centerY - py, dz = g.centerZ - pz;
        const Float4 d2 = dx * dx + dy * dy + dz * dz;
        const Mask4 outside = d2 > g.radiusSquared;
        const Float4 inside = capped(g.scale / g.radiusSquared);
        const Float4 distance = squareRoot(d2);
        const Float4 inverse = splat(1.0f) / distance;
        const Float4 wx = dx * inverse, wy = dy * inverse, wz = dz * inverse;
        const Float4 sin2 = g.radiusSquared / d2;
        const Float4 cosBound = squareRoot(splat(1.0f) - sin2), sinBound = squareRoot(sin2);
        Float4 cosEmitter = -(g.directionX * wx + g.directionY * wy + g.directionZ * wz);
        cosEmitter = g.twoSided ? absolute(cosEmitter) : cosEmitter;
        const Float4 emitter = cosineBound(cosEmitter, cosBound, sinBound);
        const Float4 receiver = hasNormal ? cosineBound(nx * wx + ny * wy + nz * wz, cosBound, sinBound) : splat(1.0f);
        const Float4 beyond = capped(g.scale * emitter * receiver / d2);
        const Float4 weights = seen ? (outside ? beyond : inside) : splat(0.0f);
        const std::size_t lanes = std::min<std::size_t>(4, m_count - group * 4);
        for (std::size_t lane = 0; lane < lanes; ++lane) out[group * 4 + lane] = weights[lane];
    }
}

}  // namespace versor
