// A triangle area light: sampling a point on it as seen from a receiver, and the matching
// density for a direction that hit it. Where the triangle subtends a solid angle large enough to
// matter (and not so large that the construction gets inaccurate) directions are sampled
// uniformly in that solid angle (SphericalTriangle); elsewhere points are sampled uniformly by
// area and converted to solid angle. The choice depends on the receiver point alone, and the
// pdf of sample() and pdf() come from the same functions, so the two MIS strategies see the
// same density for the same direction, to the bit.
#pragma once

#include <cmath>
#include <limits>
#include <optional>

#include "renderer/lights/emissive_triangle.h"
#include "renderer/lights/light_sample.h"
#include "renderer/lights/spherical_triangle.h"
#include "renderer/math/lanes.h"
#include "renderer/math/vec2.h"
#include "renderer/sampling/warp.h"

namespace versor {

/// The point of triangle (p0, p1, p2) at barycentrics (b.x, b.y, 1 - b.x - b.y).
template <typename F>
Vector3<F> trianglePoint(const Vector3<F>& p0, const Vector3<F>& p1, const Vector3<F>& p2, const Vector2<F>& b) {
    return p0 * b.x + p1 * b.y + p2 * (1.0f - b.x - b.y);
}

/// A point of an area light as seen from a receiver: the direction and distance to it, the
/// cosine at the light, and the solid-angle density of sampling it uniformly by area.
template <typename F>
struct AreaLightArrival {
    Vector3<F> wi;
    F distance;
    F cosLight;  // between the light's normal and the direction toward the receiver
    F pdf;       // 0 where it would not be finite (edge-on, coincident points)
};

/// The arrival at referencePoint from lightPoint, a point of the triangle with unit normal
/// `normal` and 1 / area `inverseArea`; written once for one lane and eight.
template <typename F>
VERSOR_LANE_INLINE AreaLightArrival<F> areaLightArrival(const Vector3<F>& normal, F inverseArea,
                                                        const Vector3<F>& referencePoint,
                                                        const Vector3<F>& lightPoint) {
    const Vector3<F> d = lightPoint - referencePoint;
    const F distanceSquared = dot(d, d);
    const F distance = squareRoot(distanceSquared);
    const F inverseDistance = 1.0f / distance;
    // p_omega = p_area * d^2 / |cos theta_light|, the Jacobian from area to solid angle,
    // = p_area * d^3 / |n . d|: that division does not wait for the square root and the
    // one before it, which are on the path to wi.
    const F projected = -dot(normal, d);  // |d| cos theta_light
    const F pdf = (inverseArea * distanceSquared / absolute(projected)) * distance;
    // Coincident points, edge-on (cos = 0) or overflowing distances give 0, inf or NaN: no
    // finite density there.
    const MaskOf<F> finite = (distanceSquared > 0.0f) & (pdf < std::numeric_limits<float>::infinity());
    return {d * inverseDistance, distance, projected * inverseDistance, select(finite, pdf, F{})};
}

/// Whether a point of a light with that arrival carries light to the receiver: a finite
/// density, and the emitting side (either, if `twoSided`) facing it.
template <typename F>
MaskOf<F> arrivalCarriesLight(const AreaLightArrival<F>& g, MaskOf<F> twoSided) {
    return (g.pdf != 0.0f) & (twoSided | (g.cosLight > 0.0f));
}

class AreaLight {
public:
    /// Throws versor::Error (naming the instance and primitive ids) if a vertex is not finite
    /// or the radiance is not finite and non-negative. A zero-area triangle is accepted and has
    /// zero power; the LightSampler leaves such lights out. Directions are sampled by solid
    /// angle from receivers where the triangle subtends between minSolidAngle and
    /// kMaxSolidAngle sr, by area elsewhere (minSolidAngle = +infinity: always by area).
    explicit AreaLight(const EmissiveTriangle& triangle, float minSolidAngle = kDefaultMinSolidAngle);

    /// Below this solid angle (sr) area sampling is as good (1/d^2 and the light's cosine
    /// barely vary over the triangle) and the spherical construction loses precision; pbrt-v4's
    /// MinSphericalSampleArea.
    static constexpr float kDefaultMinSolidAngle = 3e-4f;
    /// Above this (close to a hemisphere, 2 pi) the construction is numerically unreliable;
    /// pbrt-v4's MaxSphericalSampleArea.
    static constexpr float kMaxSolidAngle = 6.22f;

    /// The triangle as given (ids, vertices, radiance, sidedness).
    const EmissiveTriangle& triangle() const { return m_triangle; }
    /// Surface area (m^2), computed in double precision.
    float area() const { return m_area; }
    /// Unit geometric normal, normalize((p1 - p0) x (p2 - p0)); zero for a zero-area triangle.
    const Vec3f& normal() const { return m_normal; }
    /// Emitted flux in luminance units: pi * area * luminance(radiance), twice that if
    /// two-sided (a Lambertian emitter of radiance L sends pi L per unit area to each side).
    double power() const;

    /// Radiance leaving the light in direction w (pointing away from the surface): the
    /// radiance on the emitting side(s), black on the back of a one-sided light.
    Rgb emitted(const Vec3f& w) const;

    /// Samples a point on the triangle (u in [0, 1)^2) and returns it as a direction from
    /// referencePoint with its solid-angle density: 1 / Omega where solidAngleDensity() is
    /// positive, else (uniform by area) area^-1 * d^2 / |cos theta_light|. pdf excludes the
    /// light-selection probability and lightIndex is left 0. Returns nullopt if the sample
    /// carries no light: the back of a one-sided light, a point seen exactly edge-on or
    /// coinciding with the reference point.
    std::optional<LightSample> sample(const Vec3f& referencePoint, const Vec2f& u) const {
        const EmissiveTriangle& t = m_triangle;
        const float sphericalPdf = solidAngleDensity(referencePoint);
        std::optional<Vec2f> b;
        if (sphericalPdf > 0.0f)
            b = sampleSphericalTriangle(referencePoint, t.p0, t.p1, t.p2, u);
        else
            b = sampleUniformTriangle(u);
        if (!b) return std::nullopt;
        const Vec3f p = trianglePoint(t.p0, t.p1, t.p2, *b);
        const AreaLightArrival<float> g = areaLightArrival(m_normal, m_inverseArea, referencePoint, p);
        if (!arrivalCarriesLight(g, t.twoSided)) return std::nullopt;
        LightSample s;
        s.radiance = t.radiance;
        s.wi = g.wi;
        s.distance = g.distance;
        s.pdf = sphericalPdf > 0.0f ? sphericalPdf : g.pdf;
        s.isDelta = false;
        s.lightPoint = p;
        s.lightNormal = m_normal;
        s.lightCoordinateScale = m_coordinateScale;
        return s;
    }

    /// Solid-angle density with which sample() produces the direction from referencePoint to
    /// lightPoint (a point on this triangle), bit-identical to the pdf sample() reports for
    /// that point. It counts back-facing directions too (sample() generates them, then rejects
    /// them); 0 where the density would not be finite (edge-on, coincident points).
    float pdf(const Vec3f& referencePoint, const Vec3f& lightPoint) const {
        const float pdfArea = areaLightArrival(m_normal, m_inverseArea, referencePoint, lightPoint).pdf;
        if (pdfArea == 0.0f) return 0.0f;  // sample() rejects these points in either mode
        const float sphericalPdf = solidAngleDensity(referencePoint);
        return sphericalPdf > 0.0f ? sphericalPdf : pdfArea;
    }

    /// 1 / (solid angle the triangle subtends at referencePoint) if sample() samples by solid
    /// angle from there, else 0 (it samples by area). With solid-angle sampling off (the
    /// default) that is known without a call at every shading point.
    float solidAngleDensity(const Vec3f& referencePoint) const {
        return samplesByAreaOnly() ? 0.0f : enabledSolidAngleDensity(referencePoint);
    }
    /// 1 / area(); 0 for a zero-area triangle.
    float inverseArea() const { return m_inverseArea; }
    /// True if sample() samples by area from every receiver (solid-angle sampling off).
    bool samplesByAreaOnly() const { return !(m_minSolidAngle < std::numeric_limits<float>::infinity()); }
    /// Centre of the triangle's bounding sphere (the centroid) and that sphere's squared radius.
    const Vec3f& centroid() const { return m_centroid; }
    float boundingRadiusSquared() const { return m_boundingRadiusSquared; }
    /// The largest magnitude of the vertices' coordinates, which bounds the numbers a sampled
    /// point is computed from (Hit::coordinateScale).
    float coordinateScale() const { return m_coordinateScale; }

private:
    // solidAngleDensity() with solid-angle sampling on. Out of line: one set of bits for both
    // sample() and pdf().
    float enabledSolidAngleDensity(const Vec3f& referencePoint) const;

    EmissiveTriangle m_triangle;
    Vec3f m_normal;
    float m_area = 0.0f;
    float m_inverseArea = 0.0f;
    Vec3f m_centroid;
    float m_boundingRadiusSquared = 0.0f;
    float m_coordinateScale = 0.0f;
    float m_minSolidAngle = kDefaultMinSolidAngle;
};

}  // namespace versor
