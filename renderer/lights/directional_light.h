// A directional ("distant", sun-like) light: light from infinitely far away, specified by the
// irradiance it delivers. Without an angular diameter it is parallel light, a delta light with
// hard shadows; with one it is a sun: a disc of constant radiance around its direction, sampled
// uniformly by solid angle, whose penumbrae are as wide as the disc.
#pragma once

#include <optional>

#include "renderer/lights/light_sample.h"
#include "renderer/math/rgb.h"
#include "renderer/math/vec2.h"
#include "renderer/math/vec3.h"

namespace versor {

class DirectionalLight {
public:
    /// Light travelling in `direction` (world space; normalized here), i.e. from the light
    /// toward the scene: a sun straight overhead has direction (0, -1, 0). `irradiance` is what
    /// a surface facing the light (normal = -direction) receives, W/m^2 per channel. Throws
    /// versor::Error if the direction is zero or not finite, or the irradiance is not finite
    /// and non-negative, or angularDiameter is not in [0, pi].
    ///
    /// angularDiameter (radians) is that of the disc the light arrives from (the sun's is about
    /// 0.0093, 0.53 degrees); 0 is parallel light. With a disc, `irradiance` is still exactly
    /// what a surface facing the disc's centre receives from the whole disc: the disc's radiance
    /// is irradiance / (pi sin^2 theta), theta half the diameter (the cosine-weighted solid angle
    /// of the disc, not its solid angle 2 pi (1 - cos theta): they differ by a factor
    /// (1 + cos theta) / 2, 1 - 5.3e-6 for the sun but 0.93 for a 60 degree disc).
    DirectionalLight(const Vec3f& direction, const Rgb& irradiance, float angularDiameter = 0.0f);

    /// Unit direction in which the light travels.
    const Vec3f& direction() const { return m_direction; }
    /// Irradiance on a surface facing the light, W/m^2 per channel.
    const Rgb& irradiance() const { return m_irradiance; }
    /// True for a sun with an angular diameter, false for parallel light.
    bool hasDisc() const { return m_oneMinusCosHalfAngle > 0.0f; }
    /// The disc's half-angle theta as 1 - cos theta (exact for small angles, where cos theta
    /// rounds to 1 in float); 0 for parallel light.
    float oneMinusCosHalfAngle() const { return m_oneMinusCosHalfAngle; }
    /// Flux into a scene of bounding radius r, in luminance units: the light crossing the
    /// scene's cross-section, pi r^2 * luminance(irradiance).
    double power(double sceneRadius) const;

    /// The light seen from referencePoint: infinite distance, lightPoint = referencePoint +
    /// 2 r wi (outside a scene of bounding radius r for any reference point inside it); nullopt
    /// if the irradiance is black. Parallel light: wi = -direction, radiance = irradiance,
    /// pdf = 1. A sun: wi uniform over the disc by solid angle from u, pdf = 1 / (2 pi (1 - cos
    /// theta)), radiance the disc's. Either way isDelta: rays the BSDF samples never hit a
    /// directional light (the path tracer sees only the environment where they escape), so the
    /// light sample is the only strategy that finds it and takes weight 1, no MIS.
    std::optional<LightSample> sample(const Vec3f& referencePoint, const Vec2f& u, float sceneRadius) const;

    /// The solid-angle density with which sample() produces unit direction w: 1 / (2 pi (1 -
    /// cos theta)) inside the disc, 0 outside it; 0 for parallel light (a delta, no density).
    float pdf(const Vec3f& w) const;

private:
    Vec3f m_direction;
    Rgb m_irradiance;
    float m_oneMinusCosHalfAngle = 0.0f;
    float m_discPdf = 0.0f;  // 1 / solid angle of the disc
    Rgb m_discRadiance;      // irradiance / (pi sin^2 theta)
};

}  // namespace versor
