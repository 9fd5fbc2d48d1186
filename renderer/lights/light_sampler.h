// The scene's lights for one frame, and the light-selection strategy for next-event estimation:
// sample() picks a light and samples it; the pdf functions give, for a direction found by BSDF
// sampling, the density sample() would have produced it with, for multiple importance sampling.
// With a few lights (the usual studio set-up) the pick is local: each light's probability is
// its LightBounds importance at the shading point (distance, orientation, the receiver's
// horizon) over the sum of all of them; with many it is by power alone, the same everywhere.
// Built once per frame; every query is const, allocation-free and safe to call from many threads.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "renderer/lights/alias_table.h"
#include "renderer/lights/area_bounds_lanes.h"
#include "renderer/lights/area_light.h"
#include "renderer/lights/directional_light.h"
#include "renderer/lights/disk_light.h"
#include "renderer/lights/emissive_triangle.h"
#include "renderer/lights/environment_light.h"
#include "renderer/lights/light_bounds.h"
#include "renderer/lights/light_sample.h"
#include "renderer/lights/point_light.h"
#include "renderer/lights/sphere_light.h"
#include "renderer/lights/spot_light.h"
#include "renderer/math/vec2.h"
#include "renderer/math/vec3.h"

namespace versor {

/// Everything that emits light in one frame, handed to the LightSampler.
struct LightSet {
    /// Every emissive triangle, world space, this frame.
    std::vector<EmissiveTriangle> triangles;
    /// Point lights, world space.
    std::vector<PointLight> pointLights;
    /// Spot lights, world space.
    std::vector<SpotLight> spotLights;
    /// Sphere and disk lights, world space: emitters that are not scene geometry, which rays
    /// find through LightSampler::forEachShapeLightCrossing.
    std::vector<SphereLight> sphereLights;
    std::vector<DiskLight> diskLights;
    /// Directional lights, world space.
    std::vector<DirectionalLight> directionalLights;
    /// The environment, if any (nothing arrives from escaped rays otherwise).
    std::optional<EnvironmentLight> environment;
    /// False: camera rays that escape see black (a turntable's plain background) while every
    /// other ray sees the environment, which so still lights the scene.
    bool environmentCameraVisible = true;
    /// What camera rays that escape see instead of the environment (a studio backdrop), while
    /// every other ray sees the environment; with environmentCameraVisible only.
    std::optional<Rgb> cameraBackground;
    /// Radius of a sphere bounding the scene's geometry (finite, >= 0). It sizes the power of
    /// directional and environment lights and places their shadow-ray targets. 0 (an empty or
    /// point-sized scene) is treated as 1, which keeps those lights selectable.
    float sceneRadius = 0.0f;
};

/// How the LightSampler chooses lights and samples area lights.
struct LightSamplerSettings {
    /// Local (per shading point) selection for scenes with at most this many lights; above it,
    /// by power (local selection costs O(lights) per sample and per MIS lookup). 0: by power.
    std::size_t maxLocalLights = 16;
    /// Area lights are sampled by solid angle from receivers where they subtend at least this
    /// (sr; see AreaLight), by area elsewhere. Off (+infinity) by default: on the turntable
    /// studio it saves less at equal time than at equal samples, and on the Cornell box it
    /// costs more time than it saves noise (benchmarks/README.md has the figures).
    float minSolidAngle = std::numeric_limits<float>::infinity();
};

class LightSampler {
public:
    /// The most lights local selection handles (its weights live on the stack).
    static constexpr std::size_t kMaxLocalLights = 64;

    /// Lights are numbered area lights first (in the order of the triangles that emit), then
    /// point lights, spot lights, sphere lights, disk lights, directional lights, and the
    /// environment last. Triangles with
    /// zero area or black radiance are not lights (they carry no power; findAreaLight() does
    /// not find them).
    /// Selection is local (see LightBounds) if there are 2 to settings.maxLocalLights lights
    /// (capped at kMaxLocalLights), unless they are the triangles of one flat emitter facing
    /// one way (where power, i.e. area, is nearly as good and cheaper); otherwise it is
    /// proportional to power() of each light
    /// (see each class; directional and environment lights count the flux entering the scene's
    /// bounding sphere), uniform if all powers are zero. Throws versor::Error for an invalid
    /// triangle, a triangle id pair given twice, a negative or non-finite scene radius, or 2^32
    /// or more lights.
    explicit LightSampler(const LightSet& lights, const LightSamplerSettings& settings = {});

    /// Number of lights (the range of lightIndex).
    std::size_t lightCount() const { return m_lightCount; }
    /// Number of area lights; they have indices 0 .. areaLightCount() - 1.
    std::size_t areaLightCount() const { return m_areaLights.size(); }
    /// True if selection depends on the shading point (few lights), false if by power.
    bool selectsLocally() const { return m_localSelection; }
    /// The table sample() chooses lights from when it selects by power; nullptr if local or
    /// there are no lights.
    const AliasTable* powerSelection() const { return m_selection && !m_localSelection ? &*m_selection : nullptr; }
    /// The area lights, light indices 0 .. areaLightCount() - 1.
    std::span<const AreaLight> areaLights() const { return m_areaLights; }
    /// The probability that sample() chooses light i from referencePoint with receiver normal
    /// `normal` (unit, or zero for none; see sample()); 0 for i >= lightCount().
    float selectionProbability(std::size_t lightIndex, const Vec3f& referencePoint, const Vec3f& normal) const;

    /// Chooses a light and samples it with one point u of [0, 1)^2, as seen from
    /// referencePoint on a surface whose unit normal `normal` points to the side light is
    /// gathered from (lights wholly behind it are never chosen), or a zero normal if no such
    /// side is known. u.x chooses the light; what is left of it (its place within the chosen
    /// light's share of [0, 1), stretched back over [0, 1): uniform whichever light is chosen)
    /// and u.y sample the light. One stratified 2D sample so serves both, one sampler draw
    /// fewer per shading point, and the choice is stratified along with the point. The pdf
    /// includes the selection probability. nullopt if there are no lights or the sample carries
    /// no light (back of a one-sided emitter, black texel, ...).
    std::optional<LightSample> sample(const Vec3f& referencePoint, const Vec3f& normal, const Vec2f& u) const {
        if (m_lightCount == 0) return std::nullopt;
        AliasTable::Sample chosen;
        if (m_localSelection) {
            const std::optional<AliasTable::Sample> local = chooseLocally(referencePoint, normal, u.x);
            if (!local) return std::nullopt;  // no light can reach this point
            chosen = *local;
        } else {
            chosen = m_selection->sample(u.x);
        }
        const Vec2f uLight{chosen.remainder, u.y};
        // Area lights inline (the common case, at every shading point); the rest out of line.
        // Each branch finishes its own sample: a single optional that either branch's result is
        // copied into costs a store-forwarding stall per shading point.
        if (chosen.index < m_areaLights.size()) {
            std::optional<LightSample> s = m_areaLights[chosen.index].sample(referencePoint, uLight);
            if (s && !includeSelection(*s, chosen)) s.reset();
            return s;
        }
        std::optional<LightSample> s = sampleOtherLight(chosen.index, referencePoint, uLight);
        if (s && !includeSelection(*s, chosen)) s.reset();
        return s;
    }
    /// sample() without a receiver normal.
    std::optional<LightSample> sample(const Vec3f& referencePoint, const Vec2f& u) const {
        return sample(referencePoint, Vec3f{}, u);
    }

    /// The light index of the triangle a ray hit, or nullopt if that triangle is not a light.
    /// O(log n) in the number of area lights.
    std::optional<std::uint32_t> findAreaLight(std::uint32_t instanceId, std::uint32_t primitiveId) const;
    /// Area light i (i < areaLightCount()), e.g. for its emitted() radiance at a hit.
    const AreaLight& areaLight(std::uint32_t lightIndex) const;
    /// Solid-angle density, selection included, with which sample() produces the direction from
    /// referencePoint (receiver normal `normal`, as given to sample()) to lightPoint on area
    /// light i (i < areaLightCount()). Bit-identical to the pdf of a sample() that returned
    /// that lightPoint for the same point and normal.
    float pdfAreaLight(std::uint32_t lightIndex, const Vec3f& referencePoint, const Vec3f& normal,
                       const Vec3f& lightPoint) const;
    /// pdfAreaLight() without a receiver normal.
    float pdfAreaLight(std::uint32_t lightIndex, const Vec3f& referencePoint, const Vec3f& lightPoint) const {
        return pdfAreaLight(lightIndex, referencePoint, Vec3f{}, lightPoint);
    }

    /// True if there are sphere or disk lights, which rays must be tested against
    /// (forEachShapeLightCrossing) since the scene's geometry does not hold them.
    bool hasShapeLights() const { return !m_sphereLights.empty() || !m_diskLights.empty(); }

    /// A sphere or disk light that a ray crosses on its emitting side: the radiance it sends
    /// back along the ray, and the solid-angle density, selection included, with which
    /// sample() from the ray's shading point would have produced that direction (for MIS).
    struct ShapeLightCrossing {
        Rgb radiance;
        float pdf = 0.0f;
    };
    /// Calls visit(ShapeLightCrossing) for every sphere and disk light that the ray from
    /// `origin` along `direction` meets from outside (sphere) or on an emitting face (disk)
    /// at t in (0, tMax), skipping those hidden from camera rays if cameraRay. The densities
    /// are those of sample() from referencePoint with receiver normal `normal` (the shading
    /// point the ray left, before its origin was pushed off the surface); they are not needed
    /// for a camera ray, which no light sample competes with, and are 0 then. Shape lights do
    /// not occlude each other: a ray through a sphere light sees what is behind it too, as it
    /// does the scene (they are not geometry, and no light sample is blocked by them).
    template <typename Visit>
    void forEachShapeLightCrossing(const Vec3f& origin, const Vec3f& direction, float tMax, bool cameraRay,
                                   const Vec3f& referencePoint, const Vec3f& normal, Visit&& visit) const {
        for (std::size_t i = 0; i < m_sphereLights.size(); ++i) {
            const SphereLight& light = m_sphereLights[i];
            if (cameraRay && !light.cameraVisible()) continue;
            if (!light.intersect(origin, direction, tMax)) continue;
            const float pdf = cameraRay ? 0.0f : pdfSphereLight(i, referencePoint, normal);
            visit(ShapeLightCrossing{light.radiance(), pdf});
        }
        for (std::size_t i = 0; i < m_diskLights.size(); ++i) {
            const DiskLight& light = m_diskLights[i];
            if (cameraRay && !light.cameraVisible()) continue;
            const std::optional<Vec3f> point = light.intersect(origin, direction, tMax);
            if (!point) continue;
            const float pdf = cameraRay ? 0.0f : pdfDiskLight(i, referencePoint, normal, *point);
            visit(ShapeLightCrossing{light.radiance(), pdf});
        }
    }
    /// Solid-angle density, selection included, with which sample() produces a direction
    /// towards sphere light i (of LightSet::sphereLights) from referencePoint with receiver
    /// normal `normal`; bit-identical to sample()'s pdf for it.
    float pdfSphereLight(std::size_t sphereIndex, const Vec3f& referencePoint, const Vec3f& normal) const;
    /// The same for the direction to lightPoint on disk light i (of LightSet::diskLights).
    float pdfDiskLight(std::size_t diskIndex, const Vec3f& referencePoint, const Vec3f& normal,
                       const Vec3f& lightPoint) const;

    /// What a camera ray that escapes in world direction w sees: black where the camera does
    /// not see the environment (LightSet::environmentCameraVisible), else
    /// LightSet::cameraBackground or the environment's radiance.
    Rgb cameraBackground(const Vec3f& w) const {
        if (!m_cameraSeesEnvironment) return Rgb{};
        return m_cameraBackground ? *m_cameraBackground : environmentRadiance(w);
    }
    /// The environment, or nullptr if there is none.
    const EnvironmentLight* environment() const { return m_environment ? &*m_environment : nullptr; }
    /// Radiance of an escaped ray travelling in world direction w (black without environment).
    Rgb environmentRadiance(const Vec3f& w) const;
    /// Solid-angle density, selection included, with which sample() from referencePoint with
    /// receiver normal `normal` produces world direction w from the environment (0 without
    /// environment). Bit-identical to sample()'s pdf for w.
    float pdfEnvironment(const Vec3f& referencePoint, const Vec3f& normal, const Vec3f& w) const;

private:
    struct AreaKey {
        std::uint64_t key;  // instanceId << 32 | primitiveId
        std::uint32_t lightIndex;
    };

    // Local selection: light i's weight is its importance at (p, n) and its probability that
    // over their sum, computed by one out-of-line function for sample() and the pdfs alike.
    // nullopt if every weight is zero.
    std::optional<AliasTable::Sample> chooseLocally(const Vec3f& p, const Vec3f& n, float u) const;
    float localProbability(std::size_t index, const Vec3f& p, const Vec3f& n) const;
    float localWeights(const Vec3f& p, const Vec3f& n, float* weights) const;
    float probability(std::size_t index, const Vec3f& p, const Vec3f& n) const {
        return m_localSelection ? localProbability(index, p, n) : m_selection->probability(index);
    }

    // Folds the choice into a light's own sample; false if the pdf underflows to no usable
    // density. The pdf functions compute the same product (multiplication commutes exactly in
    // IEEE), so they agree with sample() to the bit.
    static bool includeSelection(LightSample& s, const AliasTable::Sample& chosen) {
        s.pdf *= chosen.probability;
        s.lightIndex = std::uint32_t(chosen.index);
        return s.pdf > 0.0f;
    }

    // A point, spot, sphere, disk, directional or environment light: index >= areaLightCount().
    std::optional<LightSample> sampleOtherLight(std::size_t index, const Vec3f& referencePoint, const Vec2f& u2D) const;

    std::vector<AreaLight> m_areaLights;
    std::vector<PointLight> m_pointLights;
    std::vector<SpotLight> m_spotLights;
    std::vector<SphereLight> m_sphereLights;
    std::vector<DiskLight> m_diskLights;
    std::vector<DirectionalLight> m_directionalLights;
    std::optional<EnvironmentLight> m_environment;
    std::vector<AreaKey> m_areaKeys;        // sorted by key
    std::optional<AliasTable> m_selection;  // by power, when not local
    std::vector<LightBounds> m_bounds;      // per light, when local
    AreaBoundsLanes m_areaBounds;           // m_bounds' triangle lights, in lanes
    bool m_localSelection = false;
    bool m_cameraSeesEnvironment = true;
    std::optional<Rgb> m_cameraBackground;
    float m_sceneRadius = 1.0f;
    std::size_t m_lightCount = 0;
};

}  // namespace versor
