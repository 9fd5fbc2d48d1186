// A disk light: a flat disc of radius r emitting a constant radiance from its front (the side
// its normal points to), or from both faces if two-sided (a Lambertian emitter, Blender's disk
// area light). Like the sphere light it is not scene geometry: it casts no shadow and
// BSDF-sampled rays find it by intersecting it here (intersect()). Sampled uniformly by area
// (the concentric map) and converted to solid angle, as the triangle area lights are from
// most receivers; no solid-angle sampling of the disc's projection (an ellipse-bounded region
// with no closed-form inverse): close to a large disc that leaves more noise than a sphere
// light's cone sampling.
#pragma once

#include <optional>

#include "renderer/lights/light_sample.h"
#include "renderer/math/rgb.h"
#include "renderer/math/vec2.h"
#include "renderer/math/vec3.h"

namespace versor {

class DiskLight {
public:
    /// A disc centred on `center` (world space) facing `normal` (normalized here) of `radius`
    /// > 0, emitting `radiance` (W/(m^2 sr) per channel) towards its normal's side, or both if
    /// twoSided; hidden from camera rays if not cameraVisible. Throws versor::Error if the
    /// centre or normal is not finite, the normal is zero, the radius is not finite and
    /// positive, or the radiance is not finite and non-negative.
    DiskLight(const Vec3f& center, const Vec3f& normal, float radius, const Rgb& radiance, bool twoSided = false,
              bool cameraVisible = true);

    const Vec3f& center() const { return m_center; }
    /// Unit normal: the emitting side of a one-sided disc.
    const Vec3f& normal() const { return m_normal; }
    float radius() const { return m_radius; }
    const Rgb& radiance() const { return m_radiance; }
    bool twoSided() const { return m_twoSided; }
    bool cameraVisible() const { return m_cameraVisible; }
    /// pi r^2.
    float area() const { return m_area; }
    /// Emitted flux in luminance units: pi * area * luminance(radiance), twice that if
    /// two-sided.
    double power() const;

    /// A point uniform on the disc by area (u in [0, 1)^2) as a direction from referencePoint,
    /// pdf = d^2 / (area |cos theta_light|), excluding the light-selection probability.
    /// nullopt if the point shows its back (one-sided) or is seen edge-on or at the receiver.
    std::optional<LightSample> sample(const Vec3f& referencePoint, const Vec2f& u) const;

    /// The solid-angle density with which sample() produces the direction from referencePoint
    /// to lightPoint (a point of the disc), bit-identical to sample()'s pdf for that point.
    float pdf(const Vec3f& referencePoint, const Vec3f& lightPoint) const;

    /// The point where the ray from origin along `direction` crosses the disc at t in
    /// (0, tMax) (t in units of |direction|) from a side that emits (either if two-sided);
    /// nullopt if it misses, is parallel to the disc, or meets its back.
    std::optional<Vec3f> intersect(const Vec3f& origin, const Vec3f& direction, float tMax) const;

private:
    Vec3f m_center;
    Vec3f m_normal;
    Vec3f m_tangent, m_bitangent;  // with the normal, an orthonormal frame of the disc
    float m_radius = 0.0f;
    float m_area = 0.0f;
    float m_inverseArea = 0.0f;
    Rgb m_radiance;
    bool m_twoSided = false;
    bool m_cameraVisible = true;
    float m_coordinateScale = 0.0f;  // bounds the coordinates of the disc's points
};

}  // namespace versor
