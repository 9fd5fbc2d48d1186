// LightBounds: see the header. AreaBoundsLanes (area_bounds_lanes.cpp) computes importance()
// of triangle lights four at a time with the same operations: a change here must be made there.
#include "renderer/lights/light_bounds.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace versor {
namespace {

// cos(max(0, theta - thetaB)) from cos theta and thetaB's cosine and sine: an upper bound on
// the cosine to any direction within thetaB of the one at angle theta.
float cosineBound(float cosTheta, float cosBound, float sinBound) {
    if (cosTheta >= cosBound) return 1.0f;
    const float sinTheta = std::sqrt(std::max(0.0f, 1.0f - cosTheta * cosTheta));
    return std::max(LightBounds::kMinCosineBound, cosTheta * cosBound + sinTheta * sinBound);
}

// Keeps an estimate finite (and sums of a few of them too) for a receiver almost on the light.
float capped(float importance) { return std::min(importance, LightBounds::kMaxImportance); }

bool isZero(const Vec3f& v) { return v.x == 0.0f && v.y == 0.0f && v.z == 0.0f; }

}  // namespace

LightBounds LightBounds::area(const AreaLight& light) {
    LightBounds b;
    b.m_kind = Kind::Area;
    const EmissiveTriangle& t = light.triangle();
    b.m_twoSided = t.twoSided;
    b.m_scale = luminance(t.radiance) * light.area();
    b.m_radiusSquared = light.boundingRadiusSquared();
    b.m_center = light.centroid();
    b.m_direction = light.normal();
    b.m_p0 = t.p0;
    b.m_p1 = t.p1;
    b.m_p2 = t.p2;
    return b;
}

LightBounds LightBounds::point(const PointLight& light) {
    LightBounds b;
    b.m_kind = Kind::Point;
    b.m_scale = luminance(light.intensity());
    b.m_center = light.position();
    return b;
}

LightBounds LightBounds::spot(const SpotLight& light) {
    LightBounds b;
    b.m_kind = Kind::Spot;
    b.m_scale = luminance(light.intensity());
    b.m_center = light.position();
    b.m_direction = light.direction();
    b.m_cosInner = light.cosInner();
    b.m_cosOuter = light.cosOuter();
    return b;
}

LightBounds LightBounds::sphere(const SphereLight& light) {
    LightBounds b;
    b.m_kind = Kind::Sphere;
    const float r = light.radius();
    b.m_scale = luminance(light.radiance()) * std::numbers::pi_v<float> * r * r;
    b.m_radius = r;
    b.m_radiusSquared = r * r;
    b.m_center = light.center();
    return b;
}

LightBounds LightBounds::disk(const DiskLight& light) {
    LightBounds b;
    b.m_kind = Kind::Disk;
    b.m_twoSided = light.twoSided();
    b.m_scale = luminance(light.radiance()) * light.area();
    b.m_radius = light.radius();
    // Rounded up a little, as an area light's, so the float sphere contains the float disc.
    b.m_radiusSquared = light.radius() * light.radius() * (1.0f + 1e-5f);
    b.m_center = light.center();
    b.m_direction = light.normal();
    return b;
}

LightBounds LightBounds::directional(const DirectionalLight& light) {
    LightBounds b;
    b.m_kind = Kind::Directional;
    b.m_scale = luminance(light.irradiance());
    b.m_direction = light.direction();
    const double oneMinusCos = light.oneMinusCosHalfAngle();
    b.m_cosDisc = float(1.0 - oneMinusCos);
    b.m_sinDisc = float(std::sqrt(oneMinusCos * (2.0 - oneMinusCos)));
    return b;
}

LightBounds LightBounds::environment(const EnvironmentLight& light, float sceneRadius) {
    LightBounds b;
    b.m_kind = Kind::Environment;
    const double r = double(sceneRadius);
    b.m_scale = float(light.power(r) / (4.0 * std::numbers::pi * r * r));
    return b;
}

__attribute__((always_inline)) inline float LightBounds::boundedImportance(const Vec3f& p, const Vec3f& n,
                                                                           bool hasNormal) const {
    const Vec3f d = m_center - p;
    const float d2 = dot(d, d);
    // Inside the bounding sphere the cosines are bounded by 1 only and d by the radius.
    if (!(d2 > m_radiusSquared)) return capped(m_scale / m_radiusSquared);
    const float distance = std::sqrt(d2);
    const Vec3f w = d * (1.0f / distance);
    const float sin2 = m_radiusSquared / d2;
    const float cosBound = std::sqrt(1.0f - sin2), sinBound = std::sqrt(sin2);
    float cosEmitter = -dot(m_direction, w);
    if (m_twoSided) cosEmitter = std::abs(cosEmitter);
    const float emitter = cosineBound(cosEmitter, cosBound, sinBound);
    const float receiver = hasNormal ? cosineBound(dot(n, w), cosBound, sinBound) : 1.0f;
    return capped(m_scale * emitter * receiver / d2);
}

float LightBounds::importance(const Vec3f& p, const Vec3f& n) const {
    const bool hasNormal = !isZero(n);
    // Triangles first and inline: they are most of a scene's lights, and every shading point
    // asks each light (LightSampler::localWeights); behind the switch with the other kinds,
    // the turntable paid 1.4 M of its 234 M instructions a frame at 64x48, 16 spp.
    if (m_kind == Kind::Area) [[likely]] {
        // Exact: a one-sided light shows its back to receivers behind or in its plane, and a
        // triangle whose vertices are all on or below the horizon is entirely below it.
        if (!m_twoSided && !(dot(p - m_p0, m_direction) > 0.0f)) return 0.0f;
        if (hasNormal && !(dot(m_p0 - p, n) > 0.0f) && !(dot(m_p1 - p, n) > 0.0f) && !(dot(m_p2 - p, n) > 0.0f))
            return 0.0f;
        return boundedImportance(p, n, hasNormal);
    }
    // The environment too: every ray that escapes asks it (LightSampler::pdfEnvironment).
    if (m_kind == Kind::Environment) return m_scale;
    return otherKindImportance(p, n, hasNormal);
}

float LightBounds::otherKindImportance(const Vec3f& p, const Vec3f& n, bool hasNormal) const {
    switch (m_kind) {
        case Kind::Directional: {
            if (!hasNormal) return m_scale;
            const float c = -dot(n, m_direction);
            if (m_sinDisc == 0.0f) return c > 0.0f ? m_scale * c : 0.0f;
            // Some of the disc is above the horizon while its centre is less than 90 degrees
            // plus its half-angle from the normal: cos > cos(90 + theta) = -sin theta.
            return c > -m_sinDisc ? m_scale * cosineBound(c, m_cosDisc, m_sinDisc) : 0.0f;
        }
        case Kind::Point:
        case Kind::Spot: {
            const Vec3f d = m_center - p;
            const float d2 = dot(d, d);
            if (!(d2 > 0.0f)) return 0.0f;
            const float c = hasNormal ? dot(n, d) / std::sqrt(d2) : 1.0f;
            if (!(c > 0.0f)) return 0.0f;
            if (m_kind == Kind::Point) return capped(m_scale * c / d2);
            // The same falloff, of the same float direction, as SpotLight::sample: a point the
            // light reaches never gets weight 0.
            const Vec3f wi = d / std::sqrt(d2);
            return capped(m_scale * spotFalloff(-dot(wi, m_direction), m_cosInner, m_cosOuter) * c / d2);
        }
        case Kind::Sphere: {
            const Vec3f d = m_center - p;
            const float d2 = dot(d, d);
            // Exact: the inside is dark, and a sphere wholly below the horizon is out of sight.
            if (!(d2 > m_radiusSquared)) return 0.0f;
            if (hasNormal && !(dot(d, n) > -m_radius)) return 0.0f;
            const float distance = std::sqrt(d2);
            const float sin2 = m_radiusSquared / d2;
            const float receiver =
                hasNormal ? cosineBound(dot(n, d) / distance, std::sqrt(1.0f - sin2), std::sqrt(sin2)) : 1.0f;
            return capped(m_scale * receiver / d2);
        }
        case Kind::Disk: {
            // Exact: a one-sided disc shows its back to receivers behind or in its plane, and
            // its highest point over the receiver's plane is the centre's height plus r times
            // the sine between the two normals.
            if (!m_twoSided && !(dot(p - m_center, m_direction) > 0.0f)) return 0.0f;
            if (hasNormal) {
                const float c = dot(m_direction, n);
                if (!(dot(m_center - p, n) + m_radius * std::sqrt(std::max(0.0f, 1.0f - c * c)) > 0.0f)) return 0.0f;
            }
            return boundedImportance(p, n, hasNormal);
        }
        case Kind::Area:
        case Kind::Environment: break;
    }
    assert(false && "importance() handles area lights and the environment");
    return 0.0f;
}

}  // namespace versor
