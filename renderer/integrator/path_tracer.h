// Unidirectional path tracing with next-event estimation and multiple importance sampling.
//
// At every surface a path reaches, one light is sampled (next-event estimation) and one BSDF
// direction is sampled to continue; light that either strategy can find is weighted by the power
// heuristic (Veach 1995), so area lights, the environment and glossy reflections of them all
// converge without fireflies from the weak strategy. Delta lights (point, directional) are
// reached by light sampling alone, specular (delta) bounces by BSDF sampling alone. Russian
// roulette ends low-throughput paths without bias.
//
// Depth: `maxDepth` counts bounces after the first hit, as Blender's "max bounces" does: 0 is
// direct lighting only; a path has at most maxDepth + 1 shading points, and the light that the
// last one's BSDF ray finds is still counted (its MIS half).
#pragma once

#include <cstdint>

#include "renderer/film/film.h"
#include "renderer/geometry/instanced_scene.h"
#include "renderer/geometry/ray.h"
#include "renderer/integrator/surface_materials.h"
#include "renderer/lights/light_sampler.h"
#include "renderer/math/rgb.h"
#include "renderer/sampling/pixel_sampler.h"

namespace versor {

struct PathTracerSettings {
    int maxDepth = 8;
    /// Russian roulette may end a path at shading points of this depth and deeper.
    int russianRouletteStartDepth = 3;
};

/// Rays traced, for the renderer's statistics.
struct RayCounts {
    std::uint64_t closest = 0;
    std::uint64_t shadow = 0;

    RayCounts& operator+=(const RayCounts& o) {
        closest += o.closest;
        shadow += o.shadow;
        return *this;
    }
};

/// What one camera path found: its radiance, and the first hit's auxiliary values.
struct PathResult {
    Rgb radiance;
    /// The first hit's BSDF albedo; black for a miss or an emitter.
    Rgb albedo;
    /// The first hit's world shading normal; zero for a miss.
    Vec3f normal;
    /// Ray parameter of the first hit (the camera ray is unit length); kFilmMissDepth for a miss.
    float distance = kFilmMissDepth;
};

/// Sampler slots a path uses: the frame renderer owns slots below kFirstPathSlot (pixel jitter,
/// lens, shutter time); shading point d starts at kFirstPathSlot + d * kSlotsPerShadingPoint.
inline constexpr std::uint32_t kFirstPathSlot = 3;
inline constexpr std::uint32_t kSlotsPerShadingPoint = 4;

class PathTracer {
public:
    /// All references must outlive the tracer; scene must be committed.
    PathTracer(const InstancedScene& scene, const SurfaceMaterials& materials, const LightSampler& lights,
               PathTracerSettings settings);

    /// Traces the path of camera ray `ray` (unit direction), counting the rays it shoots. Every
    /// ray of the path, shadow rays included, is traced at the camera ray's time.
    PathResult trace(const Ray& ray, PixelSampler& sampler, RayCounts& counts) const;

    /// trace() of a camera ray whose closest hit the caller found already (firstHit, nullopt
    /// for a miss; counted among the closest rays here), e.g. with one pixel's camera rays
    /// traced together by InstancedScene::intersectCoherent.
    PathResult trace(const Ray& ray, const std::optional<Hit>& firstHit, PixelSampler& sampler,
                     RayCounts& counts) const;

private:
    const InstancedScene& m_scene;
    const SurfaceMaterials& m_materials;
    const LightSampler& m_lights;
    PathTracerSettings m_settings;
};

}  // namespace versor
