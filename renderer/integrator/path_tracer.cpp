#include "renderer/integrator/path_tracer.h"

#include <array>
#include <cassert>
#include <limits>
#include <memory>
#include <optional>
#include <type_traits>
#include <utility>

#include "renderer/integrator/multiple_importance.h"
#include "renderer/integrator/ray_cone.h"

namespace versor {

namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

// ---- Lane `lane` of a value of one lane (itself) or eight.

float laneOf(float v, std::size_t) { return v; }
bool laneOf(bool m, std::size_t) { return m; }
const Vec3f& laneOf(const Vec3f& v, std::size_t) { return v; }
#if VERSOR_HAS_EIGHT_LANES
float laneOf(const Float8& v, std::size_t lane) { return v[lane]; }
bool laneOf(const Int8& m, std::size_t lane) { return m[lane] != 0; }
Vec3f laneOf(const Vector3<Float8>& v, std::size_t lane) { return {v.x[lane], v.y[lane], v.z[lane]}; }
#endif

void setLane(Vector3<Float8>& v, std::size_t lane, const Vec3f& value) {
    v.x[lane] = value.x;
    v.y[lane] = value.y;
    v.z[lane] = value.z;
}

// The shading point a path reached at `hit`, as the shading step reads it.
ShadingPointLanes<float> shadingPointOf(const PathState& path, const Hit& hit) {
    return {hit.position,        hit.geometricNormal, hit.shadingNormal,
            hit.coordinateScale, -path.ray.direction, path.throughput};
}

// Room for up to N values of a trivially destructible T, each made only when set: a bundle of
// a few paths would otherwise pay for initializing the room of the longest (PathState's
// members have initializers).
template <typename T, std::size_t N>
union Unconstructed {
    static_assert(std::is_trivially_destructible_v<T>);
    Unconstructed() {}
    template <typename... Args>
    void set(std::size_t i, Args&&... args) {
        std::construct_at(&items[i], std::forward<Args>(args)...);
    }
    T items[N];
};

}  // namespace

// The diffuse shading points of one round, packed eight to a group for the kernel, and which
// path each lane belongs to.
struct PathTracer::LaneGroups {
    // Each group zeroed when a bundle first uses it, so that a last group's unused lanes hold
    // values of earlier points or zeros; a bundle with no diffuse point (or no kernel) pays
    // nothing: zeroing all eight groups up front cost 0.7% of the turntable's instructions.
    Unconstructed<DiffusePointLanes, kMaxBundlePaths / kWideLanes> groups;
    std::size_t groupsMade = 0;
    std::array<std::uint8_t, kMaxBundlePaths> pathOfLane;
    std::size_t count = 0;

    // Always inlined into visit(): GCC called it out of line once visit() grew, which cost the
    // Cornell box 1.4% of its instructions.
    __attribute__((always_inline)) void queue(std::uint8_t pathIndex, const PathState& path, const Hit& hit,
                                              const Vec3f& shadingNormal, const Rgb& albedo) {
        const std::size_t groupIndex = count / kWideLanes;
        if (groupIndex == groupsMade) groups.set(groupsMade++);
        DiffusePointLanes& group = groups.items[groupIndex];
        const std::size_t lane = count % kWideLanes;
        pathOfLane[count++] = pathIndex;
        // From the hit directly, lane by lane, as shadingPointOf reads it: building one lane's
        // point first and copying it cost more than the copy saves (benchmarks/README.md).
        ShadingPointLanes<Float8>& point = group.point;
        setLane(point.position, lane, hit.position);
        setLane(point.geometricNormal, lane, hit.geometricNormal);
        setLane(point.shadingNormal, lane, shadingNormal);
        point.coordinateScale[lane] = hit.coordinateScale;
        setLane(point.wo, lane, -path.ray.direction);
        setLane(point.throughput, lane, path.throughput);
        setLane(group.albedo, lane, albedo);
        group.sampleIndex[lane] = path.sampler.sampleIndex();
    }
};

PathTracer::PathTracer(const InstancedScene& scene, const SurfaceMaterials& materials, const LightSampler& lights,
                       PathTracerSettings settings)
    : m_scene(scene), m_materials(materials), m_lights(lights), m_settings(settings),
      m_hasShapeLights(lights.hasShapeLights()) {
    if (settings.wideShading && wideShadingSupported()) m_wideLights = WideAreaLights::from(lights);
}

void PathTracer::traceBundle(std::span<const Ray> rays, std::span<const std::optional<Hit>> firstHits,
                             std::uint64_t pixelKey, std::uint32_t firstSampleIndex, std::span<PathResult> results,
                             RayCounts& counts) const {
    const std::size_t count = rays.size();
    assert(count <= kMaxBundlePaths && firstHits.size() == count && results.size() == count);
    Unconstructed<PathState, kMaxBundlePaths> paths;
    // The paths still going, by index.
    std::array<std::uint8_t, kMaxBundlePaths> active;
    for (std::size_t i = 0; i < count; ++i) {
        paths.set(i, rays[i], PixelSampler(pixelKey, firstSampleIndex + static_cast<std::uint32_t>(i)));
        paths.items[i].coneWidth = m_settings.pixelWidthAtCamera;
        active[i] = static_cast<std::uint8_t>(i);
    }
    LaneGroups lanes;

    std::size_t activeCount = count;
    // Every path still going is at the same depth: they advance one shading point a round.
    for (int depth = 0; activeCount > 0; ++depth) {
        std::size_t kept = 0;
        lanes.count = 0;
        for (std::size_t k = 0; k < activeCount; ++k) {
            const std::uint8_t i = active[k];
            PathState& path = paths.items[i];
            // The hit is passed on where it was made: the camera rays' from the caller, the
            // others' as intersect() returns them, without a copy.
            const Visit v = depth == 0 ? visit(path, firstHits[i], depth, i, lanes, counts)
                                       : visit(path, m_scene.intersect(path.ray, 0.0f, kInfinity, path.key), depth, i,
                                               lanes, counts);
            if (v == Visit::kContinues)
                active[kept++] = i;
            else if (v == Visit::kEnded)
                results[i] = path.result;
        }
        if (lanes.count > 0)
            shadeQueuedLanes(lanes, std::span(paths.items, count), pixelKey, depth, active, kept, results, counts);
        activeCount = kept;
    }
}

// Inlined at both calls in traceBundle: a call would cost more than the copy of the hit it saves.
__attribute__((always_inline)) inline PathTracer::Visit PathTracer::visit(PathState& path,
                                                                          const std::optional<Hit>& hit, int depth,
                                                                          std::uint8_t pathIndex, LaneGroups& lanes,
                                                                          RayCounts& counts) const {
    ++counts.closest;
    const SurfaceShading* shading = arrive(path, hit, depth);
    if (!shading) return Visit::kEnded;
    if (depth == 0 && shading->shadowCatcher) [[unlikely]] {
        catchShadow(path, *hit, counts);
        return Visit::kEnded;
    }
    path.coneWidth += hit->t * m_settings.pixelSpreadAngle;
    if (m_wideLights && shading->diffuse) {
        // The normal a normal map gives reaches the kernel too.
        Vec3f shadingNormal = hit->shadingNormal;
        const Rgb albedo = diffuseAlbedo(*shading, path, *hit, depth, shadingNormal);
        if (depth == 0) path.result.albedo = albedo;
        lanes.queue(pathIndex, path, *hit, shadingNormal, albedo);
        return Visit::kQueuedForLanes;
    }
    return shadeOneLane(path, *shading, *hit, depth, counts) ? Visit::kContinues : Visit::kEnded;
}

bool PathTracer::shadeOneLane(PathState& path, const SurfaceShading& shading, const Hit& hit, int depth,
                              RayCounts& counts) const {
    ShadingPointLanes<float> point = shadingPointOf(path, hit);
    const Bsdf bsdf =
        shading.uniformBsdf ? *shading.uniformBsdf : texturedSurface(shading, path, hit, depth, point.shadingNormal);
    if (depth == 0) path.result.albedo = bsdf.albedo();
    const ShadingStepResult<float> step = shadeSurface(point, bsdf, !shading.dielectric, m_lights, path.sampler.slots(),
                                                       depth, m_settings.russianRouletteStartDepth);
    return follow(path, step, 0, hit.position, counts);
}

// Inlined into visit(): its common case (a surface that does not glow) needs no call and no
// saved registers, which the out-of-line function paid on every path vertex (30 of its 42
// instructions a call on the Cornell box).
__attribute__((always_inline)) inline const SurfaceShading* PathTracer::arrive(PathState& path,
                                                                               const std::optional<Hit>& hit,
                                                                               int depth) const {
    if (m_hasShapeLights) [[unlikely]]
        addShapeLights(path, hit ? hit->t : kInfinity, depth);
    if (!hit) {
        addEscaped(path, depth);
        return nullptr;
    }
    const SurfaceShading& shading = m_materials.shading(hit->instance, hit->materialSlot);
    if (depth == 0) {
        path.result.distance = hit->t;
        path.result.normal = hit->shadingNormal;
    }
    if (shading.emitter) {
        addEmitted(path, *hit, shading);
        if (!shading.reflects) return nullptr;
    }
    if (depth > m_settings.maxDepth) return nullptr;
    return &shading;
}

void PathTracer::addEscaped(PathState& path, int depth) const {
    if (depth == 0) {
        // The camera ray's weight is 1 and its throughput 1: what it sees is added as it is.
        path.result.radiance += m_lights.cameraBackground(path.ray.direction);
        return;
    }
    const Rgb background = m_lights.environmentRadiance(path.ray.direction);
    if (isBlack(background)) return;
    const float weight =
        path.rayIsDelta ? 1.0f
                        : powerHeuristic(path.rayBsdfPdf,
                                         m_lights.pdfEnvironment(path.rayOrigin, path.rayNormal, path.ray.direction));
    path.result.radiance += hadamard(path.throughput, background) * weight;
}

void PathTracer::addEmitted(PathState& path, const Hit& hit, const SurfaceShading& shading) const {
    const EmissiveMaterial& emitter = *shading.emitter;
    if (!emitter.twoSided && !(dot(path.ray.direction, hit.geometricNormal) < 0.0f)) return;
    float weight = 1.0f;
    if (!path.rayIsDelta) {
        // A triangle that is not a light (e.g. of an emitter that moves during the shutter,
        // which next-event estimation leaves out) has no competing strategy: BSDF sampling
        // alone finds it, with weight 1.
        const auto light = m_lights.findAreaLight(static_cast<std::uint32_t>(hit.instance), hit.primitive);
        if (light)
            weight = powerHeuristic(path.rayBsdfPdf,
                                    m_lights.pdfAreaLight(*light, path.rayOrigin, path.rayNormal, hit.position));
    }
    Rgb radiance = emitter.radiance;
    if (shading.emissionTexture) {
        // Not a light (RenderWorld::gatherLights), so the weight above is 1; the cone's width is
        // the hit's (visit() widens path.coneWidth after this).
        const TexturePoint at = texturePoint(path, hit, path.coneWidth + hit.t * m_settings.pixelSpreadAngle);
        radiance = hadamard(radiance, shading.emissionTexture->lookup(at).rgb());
    }
    path.result.radiance += hadamard(path.throughput, radiance) * weight;
}

void PathTracer::addShapeLights(PathState& path, float tMax, int depth) const {
    m_lights.forEachShapeLightCrossing(
        path.ray.origin, path.ray.direction, tMax, depth == 0, path.rayOrigin, path.rayNormal,
        [&](const LightSampler::ShapeLightCrossing& crossing) {
            const float weight = path.rayIsDelta ? 1.0f : powerHeuristic(path.rayBsdfPdf, crossing.pdf);
            path.result.radiance += hadamard(path.throughput, crossing.radiance) * weight;
        });
}

void PathTracer::catchShadow(PathState& path, const Hit& hit, RayCounts& counts) const {
    // The camera sees the background here, as where it misses: no distance or normal.
    path.result.distance = kFilmMissDepth;
    path.result.normal = Vec3f{};
    ShadowCatch& caught = path.result.catcher;
    caught.caught = true;
    caught.background = m_lights.cameraBackground(path.ray.direction);
    // The light arriving on the side the camera sees, whatever the material does with it.
    const Vec3f n = dot(path.ray.direction, hit.geometricNormal) < 0.0f ? hit.geometricNormal : -hit.geometricNormal;
    const std::optional<LightSample> light =
        m_lights.sample(hit.position, n, path.sampler.slots().point2D(firstSlotOfShadingPoint(0) + kLightSlot));
    if (!light) return;
    const float cosine = dot(light->wi, n);
    if (!(cosine > 0.0f)) return;
    const float arriving = luminance(light->radiance) * cosine / light->pdf;
    caught.unshadowed = arriving;
    ++path.key.segment;
    ++counts.shadow;
    const Vec3f origin = offsetRayOrigin(hit.position, n, light->wi, hit.coordinateScale);
    const Vec3f target = shadowRayTarget(light->lightPoint, light->lightNormal, light->wi, light->lightCoordinateScale);
    if (!blockedExceptByLights(origin, target - origin, path)) caught.lit = arriving;
}

bool PathTracer::blockedExceptByLights(const Vec3f& origin, const Vec3f& toTarget, const PathState& path) const {
    // A light's own geometry (the turntable's panels) blocks the light behind it, but that is
    // not a shadow to catch: the catcher would wear speckled shadows of every panel against
    // the environment. So the segment is followed through lights, from just past each one.
    // A surface that glows and also reflects (a principled material's emission: a lit screen,
    // a lamp's shade) is part of the model and casts its shadow. (A shadow ray past
    // kMaxEmittersCrossed lights counts as blocked.)
    constexpr int kMaxEmittersCrossed = 8;
    float tMin = 0.0f;
    for (int crossed = 0; crossed <= kMaxEmittersCrossed; ++crossed) {
        const std::optional<Hit> hit =
            m_scene.intersect({origin, toTarget, path.ray.time}, tMin, kShadowRayTMax, path.key);
        if (!hit) return false;
        const SurfaceShading& surface = m_materials.shading(hit->instance, hit->materialSlot);
        if (!surface.emitter || surface.reflects) return true;
        tMin = std::nextafter(hit->t, kInfinity) * (1.0f + 1e-5f);
    }
    return true;
}

// Inlined into visit(): out of line, its call cost 2 M of the 355 M instructions of the Cornell
// box at 64x64, 16 spp.
__attribute__((always_inline)) inline Rgb PathTracer::diffuseAlbedo(const SurfaceShading& shading, PathState& path,
                                                                    const Hit& hit, int depth,
                                                                    Vec3f& shadingNormal) const {
    if (shading.uniformBsdf) return std::get<DiffuseBsdf>(shading.uniformBsdf->variant()).albedo();
    return std::get<DiffuseBsdf>(texturedSurface(shading, path, hit, depth, shadingNormal).variant()).albedo();
}

Bsdf PathTracer::texturedSurface(const SurfaceShading& shading, PathState& path, const Hit& hit, int depth,
                                 Vec3f& shadingNormal) const {
    const TexturePoint point = texturePoint(path, hit, path.coneWidth);
    if (const NormalMap* normalMap = shading.normalMap) {
        shadingNormal = mappedShadingNormal(hit.shadingNormal, hit.geometricNormal, -path.ray.direction,
                                            m_scene.worldTangent(hit, path.ray.time),
                                            tangentSpaceNormal(normalMap->map.lookup(point).rgb(), normalMap->scale));
        if (depth == 0) path.result.normal = shadingNormal;
    }
    if (shading.vertexColors) return *makeBsdf(*shading.material, point, m_scene.vertexColor(hit));
    return *makeBsdf(*shading.material, point);
}

TexturePoint PathTracer::texturePoint(const PathState& path, const Hit& hit, float coneWidth) const {
    return {m_scene.textureCoordinates(hit), textureFootprint(coneWidth, dot(path.ray.direction, hit.geometricNormal),
                                                              m_scene.uvLengthPerWorldLength(hit))};
}

template <typename F>
bool PathTracer::follow(PathState& path, const ShadingStepResult<F>& step, std::size_t lane, const Vec3f& position,
                        RayCounts& counts) const {
    // The shadow ray and the next one leave the shading point: the path's next vertex.
    ++path.key.segment;
    const ShadowRayLanes<F>& shadow = step.shadowRay;
    if (laneOf(shadow.traced, lane)) {
        ++counts.shadow;
        if (!m_scene.occluded(laneOf(shadow.origin, lane), laneOf(shadow.direction, lane), kShadowRayTMax,
                              path.ray.time, path.key))
            path.result.radiance += laneOf(shadow.unoccluded, lane);
    }
    const ContinuationLanes<F>& next = step.next;
    if (!laneOf(next.continues, lane)) return false;
    path.throughput = laneOf(next.throughput, lane);
    path.rayIsDelta = laneOf(next.isDelta, lane);
    path.rayBsdfPdf = laneOf(next.bsdfPdf, lane);
    path.rayOrigin = position;
    path.rayNormal = laneOf(next.lightSide, lane);
    path.ray = {laneOf(next.origin, lane), laneOf(next.direction, lane), path.ray.time};
    return true;
}

__attribute__((always_inline)) inline void PathTracer::shadeQueuedLanes(
    LaneGroups& lanes, std::span<PathState> paths, std::uint64_t pixelKey, int depth, std::span<std::uint8_t> active,
    std::size_t& kept, std::span<PathResult> results, RayCounts& counts) const {
#if VERSOR_HAS_EIGHT_LANES
    for (std::size_t group = 0; group * kWideLanes < lanes.count; ++group) {
        const DiffusePointLanes& points = lanes.groups.items[group];
        const ShadingStepResult<Float8> step =
            shadeDiffuseEightLanes(*m_wideLights, pixelKey, depth, m_settings.russianRouletteStartDepth, points);
        const std::size_t used = std::min<std::size_t>(kWideLanes, lanes.count - group * kWideLanes);
        for (std::size_t lane = 0; lane < used; ++lane) {
            const std::uint8_t i = lanes.pathOfLane[group * kWideLanes + lane];
            PathState& path = paths[i];
            if (follow(path, step, lane, laneOf(points.point.position, lane), counts))
                active[kept++] = i;
            else
                results[i] = path.result;
        }
    }
#else
    // No eight-lane kernel in this build: nothing is queued (m_wideLights stays empty).
    assert(lanes.count == 0);
    (void)lanes, (void)paths, (void)pixelKey, (void)depth, (void)active, (void)kept, (void)results, (void)counts;
#endif
}

}  // namespace versor
