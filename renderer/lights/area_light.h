// A triangle area light: uniform sampling of its surface, converted to solid angle at the
// receiver, and the matching density for a direction that hit it. Sampling and the density are
// inline (they run at every shading point); the pdf of sample() and pdf() come from one
// function, so the two MIS strategies see the same density for the same direction, to the bit.
#pragma once

#include <cmath>
#include <limits>
#include <optional>

#include "renderer/lights/emissive_triangle.h"
#include "renderer/lights/light_sample.h"
#include "renderer/math/vec2.h"
#include "renderer/sampling/warp.h"

namespace versor {

class AreaLight {
public:
    /// Throws versor::Error (naming the instance and primitive ids) if a vertex is not finite
    /// or the radiance is not finite and non-negative. A zero-area triangle is accepted and has
    /// zero power; the LightSampler leaves such lights out.
    explicit AreaLight(const EmissiveTriangle& triangle);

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

    /// Samples a point uniformly on the triangle (u in [0, 1)^2) and returns it as a direction
    /// from referencePoint with its solid-angle density area^-1 * d^2 / |cos theta_light|.
    /// pdf excludes the light-selection probability and lightIndex is left 0. Returns nullopt
    /// if the sample carries no light: the back of a one-sided light, a point seen exactly
    /// edge-on or coinciding with the reference point.
    std::optional<LightSample> sample(const Vec3f& referencePoint, const Vec2f& u) const {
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

    /// Solid-angle density with which sample() produces the direction from referencePoint to
    /// lightPoint (a point on this triangle), bit-identical to the pdf sample() reports for
    /// that point. It counts back-facing directions too (sample() generates them, then rejects
    /// them); 0 where the density would not be finite (edge-on, coincident points).
    float pdf(const Vec3f& referencePoint, const Vec3f& lightPoint) const {
        return geometry(referencePoint, lightPoint).pdf;
    }

private:
    struct Geometry {
        Vec3f wi;
        float distance = 0.0f;
        float cosLight = 0.0f;  // cosine between the light's normal and the direction toward the receiver
        float pdf = 0.0f;
    };
    Geometry geometry(const Vec3f& referencePoint, const Vec3f& lightPoint) const {
        Geometry g;
        const Vec3f d = lightPoint - referencePoint;
        const float distanceSquared = dot(d, d);
        if (!(distanceSquared > 0.0f)) return g;
        g.distance = std::sqrt(distanceSquared);
        g.wi = d * (1.0f / g.distance);
        g.cosLight = -dot(m_normal, g.wi);
        // p_omega = p_area * d^2 / |cos theta_light|, the Jacobian from area to solid angle.
        const float pdf = m_inverseArea * distanceSquared / std::abs(g.cosLight);
        // Edge-on (cos = 0) or overflowing distances give inf or NaN: no finite density there.
        g.pdf = pdf < std::numeric_limits<float>::infinity() ? pdf : 0.0f;
        return g;
    }

    EmissiveTriangle m_triangle;
    Vec3f m_normal;
    float m_area = 0.0f;
    float m_inverseArea = 0.0f;
};

}  // namespace versor
