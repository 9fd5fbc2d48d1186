// A sphere light: a ball of radius r whose surface emits a constant radiance outwards (a
// Lambertian emitter, Blender's point light with a radius). Not scene geometry: it casts no
// shadow and BSDF-sampled rays find it by intersecting it here (intersect()), so it sits in the
// scene like Blender's lights, which other lights' shadow rays pass through. Sampled uniformly
// in the cone it subtends from the receiver (pbrt-v4's Sphere::Sample with a reference point),
// which is exact for a sphere: every direction of the cone meets the visible cap once.
// Its inside is dark: the surface emits outwards only, so a receiver inside (or on) the
// sphere gets nothing from it, by either strategy.
#pragma once

#include <optional>

#include "renderer/lights/light_sample.h"
#include "renderer/math/rgb.h"
#include "renderer/math/vec2.h"
#include "renderer/math/vec3.h"

namespace versor {

class SphereLight {
public:
    /// A sphere centred on `center` (world space) of `radius` > 0, its surface emitting
    /// `radiance` (W/(m^2 sr) per channel) outwards; hidden from camera rays if not
    /// cameraVisible (it still lights the scene). Throws versor::Error if the centre is not
    /// finite, the radius is not finite and positive, or the radiance is not finite and
    /// non-negative.
    SphereLight(const Vec3f& center, float radius, const Rgb& radiance, bool cameraVisible = true);

    const Vec3f& center() const { return m_center; }
    float radius() const { return m_radius; }
    const Rgb& radiance() const { return m_radiance; }
    bool cameraVisible() const { return m_cameraVisible; }
    /// Emitted flux in luminance units: pi * area * luminance(radiance), the area 4 pi r^2.
    double power() const;

    /// A direction uniform in the cone the sphere subtends at referencePoint (u in [0, 1)^2),
    /// the point of the sphere it meets, radiance() and pdf = 1 / (the cone's solid angle);
    /// pdf excludes the light-selection probability. nullopt inside or on the sphere, or for a
    /// black light.
    std::optional<LightSample> sample(const Vec3f& referencePoint, const Vec2f& u) const;

    /// The solid-angle density with which sample() produces any direction of the cone from
    /// referencePoint (every direction that meets the sphere), bit-identical to sample()'s
    /// pdf; 0 inside or on the sphere.
    float pdf(const Vec3f& referencePoint) const;

    /// The distance t in (0, tMax), in units of |direction|, at which the ray from origin along
    /// `direction` (non-zero) enters the sphere from outside; nullopt if it misses the sphere,
    /// enters it at or beyond tMax, or starts inside it (the inside does not emit).
    std::optional<float> intersect(const Vec3f& origin, const Vec3f& direction, float tMax) const;

private:
    // 1 - cos theta_max of the cone seen from p, in double (precise for a far, small sphere),
    // or 0 inside or on the sphere: one set of bits for sample() and pdf().
    double oneMinusCosCone(const Vec3f& p) const;

    Vec3f m_center;
    float m_radius = 0.0f;
    Rgb m_radiance;
    bool m_cameraVisible = true;
    float m_coordinateScale = 0.0f;  // bounds the coordinates of the sphere's points
};

}  // namespace versor
