// A directional ("distant", sun-like) light: parallel light from infinitely far away; a delta
// light specified by the irradiance it delivers.
#pragma once

#include <optional>

#include "renderer/lights/light_sample.h"
#include "renderer/math/rgb.h"
#include "renderer/math/vec3.h"

namespace versor {

class DirectionalLight {
public:
    /// Light travelling in `direction` (world space; normalized here), i.e. from the light
    /// toward the scene: a sun straight overhead has direction (0, -1, 0). `irradiance` is what
    /// a surface facing the light (normal = -direction) receives, W/m^2 per channel. Throws
    /// versor::Error if the direction is zero or not finite, or the irradiance is not finite
    /// and non-negative.
    DirectionalLight(const Vec3f& direction, const Rgb& irradiance);

    /// Unit direction in which the light travels.
    const Vec3f& direction() const { return m_direction; }
    /// Irradiance on a surface facing the light, W/m^2 per channel.
    const Rgb& irradiance() const { return m_irradiance; }
    /// Flux into a scene of bounding radius r, in luminance units: the light crossing the
    /// scene's cross-section, pi r^2 * luminance(irradiance).
    double power(double sceneRadius) const;

    /// The light seen from referencePoint: wi = -direction, radiance = irradiance, pdf = 1,
    /// isDelta, infinite distance, lightPoint = referencePoint + 2 r wi (outside a scene of
    /// bounding radius r for any reference point inside it). nullopt if the irradiance is black.
    std::optional<LightSample> sample(const Vec3f& referencePoint, float sceneRadius) const;

private:
    Vec3f m_direction;
    Rgb m_irradiance;
};

}  // namespace versor
