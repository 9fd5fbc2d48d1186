// A spot light: a point light whose intensity falls off with the angle from its axis, to zero
// at the edge of its cone (glTF's KHR_lights_punctual spot, Blender's spot lamp). A delta light.
#pragma once

#include <optional>

#include "renderer/lights/light_sample.h"
#include "renderer/math/rgb.h"
#include "renderer/math/vec3.h"

namespace versor {

/// The fraction of a spot light's axial intensity sent in a direction whose cosine to the axis
/// is cosTheta: 1 inside the inner cone, 0 outside the outer one, and in between the reference
/// falloff of KHR_lights_punctual, the square of a ramp linear in the cosine,
/// ((cosTheta - cosOuter) / (cosInner - cosOuter))^2: steep at the inner edge, levelling off at
/// the outer one. cosInner >= cosOuter; equal cosines give a hard edge (no division: every
/// cosine is then either >= cosInner or <= cosOuter).
inline float spotFalloff(float cosTheta, float cosInner, float cosOuter) {
    if (cosTheta >= cosInner) return 1.0f;
    if (cosTheta <= cosOuter) return 0.0f;
    const float t = (cosTheta - cosOuter) / (cosInner - cosOuter);
    return t * t;
}

class SpotLight {
public:
    /// A light at `position` (world space) pointing along `direction` (normalized here), with
    /// radiant intensity `intensity` (W/sr per channel) on its axis and inside the cone of
    /// half-angle innerAngle, falling off (spotFalloff) to zero at the half-angle outerAngle
    /// (radians, 0 <= innerAngle <= outerAngle <= pi / 2, outerAngle > 0). Throws versor::Error
    /// if the position or direction is not finite, the direction is zero, the intensity is not
    /// finite and non-negative, or the angles are out of that range.
    SpotLight(const Vec3f& position, const Vec3f& direction, const Rgb& intensity, float innerAngle, float outerAngle);

    const Vec3f& position() const { return m_position; }
    /// Unit direction of the axis, from the light outwards.
    const Vec3f& direction() const { return m_direction; }
    /// Radiant intensity on the axis, W/sr per channel.
    const Rgb& intensity() const { return m_intensity; }
    float cosInner() const { return m_cosInner; }
    float cosOuter() const { return m_cosOuter; }
    /// Emitted flux in luminance units: luminance(intensity) times the falloff integrated over
    /// the sphere, 2 pi [(1 - cosInner) + (cosInner - cosOuter) / 3] (the squared ramp
    /// integrates to a third of the width of the band in cosine).
    double power() const;

    /// The light seen from referencePoint: radiance = intensity * falloff / d^2 (irradiance on
    /// a surface facing the light), pdf = 1, isDelta. nullopt if the reference point is the
    /// light's position or outside the outer cone, or the intensity is black.
    std::optional<LightSample> sample(const Vec3f& referencePoint) const;

private:
    Vec3f m_position;
    Vec3f m_direction;
    Rgb m_intensity;
    float m_cosInner = 1.0f;
    float m_cosOuter = 1.0f;
};

}  // namespace versor
