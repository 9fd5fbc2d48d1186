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

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include "renderer/geometry/instanced_scene.h"
#include "renderer/geometry/miss_depth.h"
#include "renderer/geometry/ray.h"
#include "renderer/geometry/shadow_catch.h"
#include "renderer/integrator/shading_step.h"
#include "renderer/integrator/surface_materials.h"
#include "renderer/integrator/wide_diffuse_shading.h"
#include "renderer/lights/light_sampler.h"
#include "renderer/math/rgb.h"
#include "renderer/sampling/pixel_sampler.h"

namespace versor {

struct PathTracerSettings {
    int maxDepth = 8;
    /// Russian roulette may end a path at shading points of this depth and deeper.
    int russianRouletteStartDepth = 3;
    /// traceBundle() shades diffuse points eight at a time where it can (the processor has
    /// AVX2; area lights alone, chosen by power). The image is the same to the bit either
    /// way: off is for tests that check that.
    bool wideShading = true;
    /// The spread angle of the ray cone through a pixel (Camera::pixelSpreadAngle), in
    /// radians, from which textures pick their mip level (ray_cone.h). 0 reads them at full
    /// size.
    float pixelSpreadAngle = 0.0f;
    /// The ray cone's width where camera rays start (Camera::pixelWidthAtCamera): 0 but for an
    /// orthographic camera.
    float pixelWidthAtCamera = 0.0f;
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
    /// Where the camera ray hit a shadow catcher: what it caught (the path ends there, its
    /// radiance what it met before, its first hit reported as a miss).
    ShadowCatch catcher;
};

/// A path between two of its shading points: everything the next one needs but its depth,
/// which PathTracer::traceBundle keeps for all its paths at once (they advance together).
struct PathState {
    /// The ray to trace next; its origin is offset off the surface it leaves.
    Ray ray;
    Rgb throughput{1, 1, 1};
    /// How `ray` was chosen, for weighting the light it finds against light sampling.
    bool rayIsDelta = true;  // the camera ray: no light-sampling strategy competes with it
    float rayBsdfPdf = 0.0f;
    /// The shading point `ray` leaves and the receiver normal light sampling used there.
    Vec3f rayOrigin, rayNormal;
    PixelSampler sampler;
    /// Who `ray` is to surfaces that let rays through by chance (hit_filter.h): the sampler's
    /// pixel and sample, and as segment the index of the path vertex `ray` leaves, which the
    /// shadow ray from that vertex shares.
    RayKey key;
    /// The width of the path's ray cone where `ray` starts (ray_cone.h): 0 for the camera ray.
    float coneWidth = 0.0f;
    /// What the path has found so far: its radiance grows at every shading point.
    PathResult result;

    /// A path about to trace camera ray `cameraRay` (unit direction) with `sampler`'s numbers.
    PathState(const Ray& cameraRay, const PixelSampler& pathSampler)
        : ray(cameraRay), rayOrigin(cameraRay.origin),
          sampler(pathSampler), key{pathSampler.slots().pixelKey, pathSampler.sampleIndex(), 0} {}
};

class PathTracer {
public:
    /// All references must outlive the tracer; scene must be committed.
    PathTracer(const InstancedScene& scene, const SurfaceMaterials& materials, const LightSampler& lights,
               PathTracerSettings settings);

    /// The most paths traceBundle() takes at once.
    static constexpr std::size_t kMaxBundlePaths = 64;

    /// Traces the paths of up to kMaxBundlePaths camera rays (unit directions) of one pixel,
    /// whose closest hits the caller found already (nullopt for a miss; counted among the
    /// closest rays here), e.g. with InstancedScene::intersectCoherent. Path i draws its numbers
    /// from PixelSampler(pixelKey, firstSampleIndex + i) and its result goes to results[i];
    /// every ray of a path, shadow rays included, is traced at its camera ray's time.
    ///
    /// The paths advance together, one shading point each at a time, so that their diffuse
    /// shading points can be computed eight at once (see wideShading). Each path's result
    /// depends on its own numbers alone, not on the other paths of the bundle.
    void traceBundle(std::span<const Ray> rays, std::span<const std::optional<Hit>> firstHits, std::uint64_t pixelKey,
                     std::uint32_t firstSampleIndex, std::span<PathResult> results, RayCounts& counts) const;

private:
    struct LaneGroups;
    // What became of a path at a shading point.
    enum class Visit { kEnded, kContinues, kQueuedForLanes };

    // The integrator at one shading point, `depth` (0: the camera ray's hit), in three steps:
    // arrive() adds what the path found there (the environment or an emitter's light, weighted
    // against light sampling), shadeSurface() (shading_step.h) samples a light and the BSDF,
    // and follow() traces the light sample's shadow ray and moves the path to its next ray.
    Visit visit(PathState& path, const std::optional<Hit>& hit, int depth, std::uint8_t pathIndex, LaneGroups& lanes,
                RayCounts& counts) const;
    // The shading step at `hit` with one lane (every material but the kernel's diffuse ones),
    // then follow(): false if the path ends there. Out of line: inlined into visit(), it made
    // traceBundle too large for the instruction cache.
    __attribute__((noinline)) bool shadeOneLane(PathState& path, const SurfaceShading& shading, const Hit& hit,
                                                int depth, RayCounts& counts) const;
    // What reaching `hit` (nullopt: the ray escaped) adds to the path, and at depth 0 the
    // distance and normal AOVs. The shading of the hit if the path goes on to shade it,
    // nullptr if it ends here.
    const SurfaceShading* arrive(PathState& path, const std::optional<Hit>& hit, int depth) const;
    // arrive()'s two cases that add light: a ray that escaped (at `depth`: the camera sees
    // the background, other rays the environment, weighted against light sampling), and a hit
    // on an emitter's front (or either side of a two-sided one), weighted likewise.
    __attribute__((noinline)) void addEscaped(PathState& path, int depth) const;
    __attribute__((noinline)) void addEmitted(PathState& path, const Hit& hit, const SurfaceShading& shading) const;
    // The sphere and disk lights path.ray crosses before t = tMax (its hit, or +infinity if it
    // escaped), weighted against light sampling as an emitter hit is: they are not geometry,
    // so the ray finds them here. Camera rays (depth 0) skip those hidden from the camera.
    // Out of line and cold: scenes without such lights pay one test per ray, not a call site
    // that costs arrive() registers (1.2 M instructions on the Cornell box at 64x64, 16 spp).
    __attribute__((noinline, cold)) void addShapeLights(PathState& path, float tMax, int depth) const;
    // A camera ray's hit on a shadow catcher: the background behind it, and one light sample's
    // irradiance there with and without its shadow ray's occluders (ShadowCatch). The sample
    // is drawn from the shading point's light slot, as shading it would draw it. Out of line
    // and cold, as addShapeLights.
    __attribute__((noinline, cold)) void catchShadow(PathState& path, const Hit& hit, RayCounts& counts) const;
    /// Whether something that is not a light alone (an emitter that does not reflect) lies on
    /// the shadow-catcher's shadow ray
    /// origin + t toTarget, t in [0, kShadowRayTMax].
    bool blockedExceptByLights(const Vec3f& origin, const Vec3f& toTarget, const PathState& path) const;
    // The albedo of a diffuse material (shading.diffuse) at `hit`, which `path` reached at
    // `depth`; a textured one's as texturedSurface gives it, `shadingNormal` with it.
    Rgb diffuseAlbedo(const SurfaceShading& shading, PathState& path, const Hit& hit, int depth,
                      Vec3f& shadingNormal) const;
    // The BSDF at `hit` of a material that reads textures there or of a mesh with vertex
    // colours (no uniformBsdf), and with a normal map the normal it gives, written to
    // `shadingNormal` and, at depth 0, to the normal AOV. Out of line: the untextured
    // materials' path stays as short as it was.
    Bsdf texturedSurface(const SurfaceShading& shading, PathState& path, const Hit& hit, int depth,
                         Vec3f& shadingNormal) const;
    // Where textures are read at `hit`: its uv and the footprint there of the path's ray cone,
    // `coneWidth` wide at the hit.
    TexturePoint texturePoint(const PathState& path, const Hit& hit, float coneWidth) const;
    // Lane `lane` of a shading step's result applied to `path`, whose shading point was at
    // `position`: the shadow ray traced, the path advanced. False if the path ends.
    template <typename F>
    bool follow(PathState& path, const ShadingStepResult<F>& step, std::size_t lane, const Vec3f& position,
                RayCounts& counts) const;
    // The eight-lane kernel over the points queued this round, then follow() for each.
    void shadeQueuedLanes(LaneGroups& lanes, std::span<PathState> paths, std::uint64_t pixelKey, int depth,
                          std::span<std::uint8_t> active, std::size_t& kept, std::span<PathResult> results,
                          RayCounts& counts) const;

    const InstancedScene& m_scene;
    const SurfaceMaterials& m_materials;
    const LightSampler& m_lights;
    PathTracerSettings m_settings;
    // The lights as the eight-lane kernel reads them, if traceBundle() uses it.
    std::optional<WideAreaLights> m_wideLights;
    // The light sampler has sphere or disk lights, which every ray is tested against (a
    // member, not m_lights.hasShapeLights(): arrive() reads it at every shading point).
    bool m_hasShapeLights = false;
};

}  // namespace versor
