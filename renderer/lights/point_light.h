// An isotropic point light: a delta light specified by its radiant intensity.
#pragma once

#include <optional>

#include "renderer/lights/light_sample.h"
#include "renderer/math/rgb.h"
#include "renderer/math/vec3.h"

namespace versor {

class PointLight {
public:
    /// A point at `position` (world space) radiating `intensity` in every direction. Intensity
    /// is radiant intensity, W/sr per channel: a surface at distance d facing the light receives
    /// irradiance intensity / d^2. Throws versor::Error if the position is not finite or the
    /// intensity is not finite and non-negative.
    PointLight(const Vec3f& position, const Rgb& intensity);

    /// World-space position.
    const Vec3f& position() const { return m_position; }
    /// Radiant intensity, W/sr per channel.
    const Rgb& intensity() const { return m_intensity; }
    /// Emitted flux in luminance units: 4 pi * luminance(intensity).
    double power() const;

    /// The light seen from referencePoint: radiance = intensity / d^2 (irradiance facing the
    /// light), pdf = 1, isDelta. Returns nullopt if the reference point is the light's position
    /// or the intensity is black.
    std::optional<LightSample> sample(const Vec3f& referencePoint) const;

    /// What a light at `position` of `intensity` (W/sr in every direction) sends to
    /// `referencePoint`: the point light's sample, and the spot light's before its falloff.
    static std::optional<LightSample> sampleFrom(const Vec3f& position, const Rgb& intensity,
                                                 const Vec3f& referencePoint);

private:
    Vec3f m_position;
    Rgb m_intensity;
};

}  // namespace versor
