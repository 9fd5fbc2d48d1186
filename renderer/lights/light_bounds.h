// What the light sampler knows about one light to choose among a few lights per shading point:
// a conservative estimate of the irradiance the light can deliver to a receiver at a point with
// a given normal (pbrt-v4's LightBounds::Importance for a single light: power times bounds on
// the emitter's and the receiver's cosines over the light's bounding sphere, over d^2). It is
// zero exactly where the light cannot contribute: a light entirely below the receiver's
// horizon, a receiver behind a one-sided emitter; positive everywhere else, which keeps
// selection by it unbiased.
#pragma once

#include "renderer/lights/area_light.h"
#include "renderer/lights/directional_light.h"
#include "renderer/lights/disk_light.h"
#include "renderer/lights/environment_light.h"
#include "renderer/lights/point_light.h"
#include "renderer/lights/sphere_light.h"
#include "renderer/lights/spot_light.h"
#include "renderer/math/vec3.h"

namespace versor {

class LightBounds {
public:
    /// An area light: its bounding sphere, plane and vertices; scale luminance * area.
    static LightBounds area(const AreaLight& light);
    /// A point light: scale luminance(intensity), falling off as 1/d^2.
    static LightBounds point(const PointLight& light);
    /// A spot light: as a point light, times its falloff toward the receiver, which is exact
    /// (a delta light has one direction to each point): zero outside its cone.
    static LightBounds spot(const SpotLight& light);
    /// A sphere light: scale luminance * pi r^2 (its intensity in every direction), over d^2,
    /// times a bound on the receiver's cosine over the sphere's cone; zero inside or on the
    /// sphere (which is dark there) and for a receiver with the whole sphere below its horizon.
    static LightBounds sphere(const SphereLight& light);
    /// A disk light: as an area light, over its bounding sphere (centre and radius), with the
    /// exact tests of its back (one-sided) and of the receiver's horizon.
    static LightBounds disk(const DiskLight& light);
    /// A directional light: scale luminance(irradiance), times the receiver's cosine; for a
    /// sun, times a bound on the cosine to any point of its disc (zero only for a receiver
    /// that has the whole disc below its horizon).
    static LightBounds directional(const DirectionalLight& light);
    /// The environment: its power over that of a sphere of the scene's radius, pi L for a
    /// constant environment of radiance L (what it gives an unoccluded plane). sceneRadius > 0.
    static LightBounds environment(const EnvironmentLight& light, float sceneRadius);

    /// The estimate, in luminance irradiance units, at receiver point p with unit normal n (the
    /// side light is gathered from), or the zero vector for a receiver without one (then only
    /// the distance and the emitter's orientation count). Finite and >= 0.
    float importance(const Vec3f& p, const Vec3f& n) const;

    /// Where a light passes the exact tests it can contribute, however little: its cosine
    /// bounds never go below this, so rounding cannot give it probability 0.
    static constexpr float kMinCosineBound = 1e-3f;
    /// The cap on an estimate, which keeps it finite (and sums of a few of them too) for a
    /// receiver almost on the light.
    static constexpr float kMaxImportance = 1e30f;

private:
    // Triangle lights four at a time, reading these fields.
    friend class AreaBoundsLanes;
    enum class Kind { Area, Point, Spot, Sphere, Disk, Directional, Environment };

    // The estimate of a light within the bounding sphere (m_center, m_radiusSquared) whose
    // emitter faces m_direction (both ways if m_twoSided), once the exact tests passed.
    float boundedImportance(const Vec3f& p, const Vec3f& n, bool hasNormal) const;
    // importance() of a light that is not a triangle (Kind::Area), out of line.
    __attribute__((noinline)) float otherKindImportance(const Vec3f& p, const Vec3f& n, bool hasNormal) const;

    Kind m_kind = Kind::Area;
    bool m_twoSided = false;
    float m_scale = 0.0f;
    float m_radiusSquared = 0.0f;
    float m_cosInner = 1.0f, m_cosOuter = 1.0f;  // spot: its cone
    float m_cosDisc = 1.0f, m_sinDisc = 0.0f;    // directional: a sun's disc's half-angle
    float m_radius = 0.0f;                       // sphere, disk: the radius
    Vec3f m_center;                              // area: centroid; point, spot, sphere, disk: position
    Vec3f m_direction;                           // area, disk: unit normal; spot: axis; directional: travel
    Vec3f m_p0, m_p1, m_p2;                      // area: the vertices, for the exact horizon test
};

}  // namespace versor
