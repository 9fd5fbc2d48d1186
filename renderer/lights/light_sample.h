// What sampling a light returns to the path tracer for next-event estimation.
#pragma once

#include <cstdint>
#include <limits>

#include "renderer/math/rgb.h"
#include "renderer/math/vec3.h"

namespace versor {

/// A light sample seen from a reference point. For every kind of light the path tracer's
/// contribution is bsdf(wo, wi) * radiance * |cos(wi, n)| / pdf, if the shadow ray is unoccluded.
struct LightSample {
    /// For area and environment lights and a sun's disc, the radiance arriving at the
    /// reference point from wi (before the BSDF and the receiver's cosine). For delta lights
    /// (point, spot, parallel directional), which have no solid-angle density, the irradiance
    /// on a surface facing the light (W/m^2); then `pdf` is a probability and the formula above
    /// still holds.
    Rgb radiance;
    /// Unit direction from the reference point toward the light.
    Vec3f wi;
    /// Distance from the reference point to lightPoint; +infinity for directional and
    /// environment lights.
    float distance = std::numeric_limits<float>::infinity();
    /// Solid-angle density of wi (per steradian) including the probability of choosing this
    /// light; for delta lights the probability alone. Always > 0 and finite.
    float pdf = 0.0f;
    /// True for point, spot and directional lights (a sun's disc too, though it has a density):
    /// no other strategy can find them, BSDF-sampled rays never hit them, so no MIS.
    bool isDelta = false;
    /// The target of the shadow ray: the sampled point on the light, or for directional and
    /// environment lights a point along wi beyond the scene's bounding sphere.
    Vec3f lightPoint;
    /// The unit normal of the light's surface at lightPoint, and Hit::coordinateScale's bound for
    /// that point, so that the shadow ray can end short of the light's own surface at any scale
    /// (shadowRayTarget); zero for lights that are not surfaces (point, directional, environment).
    Vec3f lightNormal;
    float lightCoordinateScale = 0.0f;
    /// Index of the chosen light in the LightSampler.
    std::uint32_t lightIndex = 0;
};

}  // namespace versor
