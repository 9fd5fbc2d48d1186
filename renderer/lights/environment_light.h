// The environment: radiance arriving from infinitely far away in every direction, either
// constant or an equirectangular image (EnvironmentMap) turned by a rotation.
#pragma once

#include <memory>
#include <optional>

#include "renderer/lights/environment_map.h"
#include "renderer/lights/light_sample.h"
#include "renderer/math/mat3.h"
#include "renderer/math/rgb.h"
#include "renderer/math/vec2.h"
#include "renderer/math/vec3.h"

namespace versor {

class EnvironmentLight {
public:
    /// The same radiance (W/(m^2 sr)) from every direction; sampled uniformly over the sphere.
    /// Throws versor::Error if it is not finite and non-negative.
    explicit EnvironmentLight(const Rgb& radiance);

    /// An image environment. A world direction w looks up the map at worldFromEnvironment^T w,
    /// so the image's -z (its centre) appears at worldFromEnvironment * (0, 0, -1). The map is
    /// shared, not copied: build it once and make a light per frame if the rotation animates.
    /// Throws versor::Error for a null map, versor::MathError if the matrix is not a rotation
    /// (orthonormal to within 1e-5 per entry, determinant +1).
    explicit EnvironmentLight(std::shared_ptr<const EnvironmentMap> map,
                              const Mat3& worldFromEnvironment = Mat3::identity());

    /// The image, or nullptr for a constant environment.
    const EnvironmentMap* map() const { return m_map.get(); }
    const Mat3& worldFromEnvironment() const { return m_worldFromEnvironment; }

    /// Radiance arriving from world direction w (of any non-zero length), e.g. for a ray that
    /// escaped the scene in direction w.
    Rgb radiance(const Vec3f& w) const;
    /// Solid-angle density with which sample() produces world direction w, excluding the
    /// light-selection probability; bit-identical to the pdf sample() reports for that w.
    float pdf(const Vec3f& w) const;

    /// A direction distributed by pdf() from u in [0, 1)^2, with radiance and pdf taken from the
    /// lookup of that direction, infinite distance and lightPoint = referencePoint + 2 r wi
    /// (r = sceneRadius). pdf excludes the selection probability; nullopt where the radiance is
    /// black or the density is 0 (the poles).
    std::optional<LightSample> sample(const Vec3f& referencePoint, const Vec2f& u, float sceneRadius) const;

    /// Flux into a scene of bounding radius r, in luminance units: the flux through the sphere
    /// of radius r, pi r^2 * integral of luminance over directions (4 pi^2 r^2 L if constant).
    double power(double sceneRadius) const;

private:
    EnvironmentMap::Lookup lookup(const Vec3f& w) const;

    Rgb m_constant;
    std::shared_ptr<const EnvironmentMap> m_map;
    Mat3 m_worldFromEnvironment = Mat3::identity();
    Mat3 m_environmentFromWorld = Mat3::identity();
};

}  // namespace versor
