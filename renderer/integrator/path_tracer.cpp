#include "renderer/integrator/path_tracer.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <limits>
#include <memory>
#include <optional>
#include <type_traits>
#include <utility>

#include "renderer/geometry/ray_offset.h"
#include "renderer/math/frame.h"

namespace versor {

namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

// Veach's power heuristic (beta = 2) for the strategy with density `a` against one with `b`.
float powerHeuristic(float a, float b) {
    const float a2 = a * a, b2 = b * b;
    if (a2 == kInfinity) return 1.0f;
    return a2 + b2 > 0.0f ? a2 / (a2 + b2) : 0.0f;
}

float maxComponent(const Rgb& c) { return std::max({c.x, c.y, c.z}); }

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

PathTracer::PathTracer(const InstancedScene& scene, const SurfaceMaterials& materials, const LightSampler& lights,
                       PathTracerSettings settings)
    : m_scene(scene), m_materials(materials), m_lights(lights), m_settings(settings) {
    if (settings.wideShading && wideShadingSupported()) m_wideLights = WideAreaLights::from(lights);
}

void PathTracer::traceBundle(std::span<const Ray> rays, std::span<const std::optional<Hit>> firstHits,
                             std::uint64_t pixelKey, std::uint32_t firstSampleIndex, std::span<PathResult> results,
                             RayCounts& counts) const {
    const std::size_t count = rays.size();
    assert(count <= kMaxBundlePaths && firstHits.size() == count && results.size() == count);
    Unconstructed<PathState, kMaxBundlePaths> paths;
    // The paths still going, by index, and those whose shading point this round is one for
    // the wide kernel, each written into its lane of `groups` as it is found.
    std::array<std::uint8_t, kMaxBundlePaths> active, wide;
    // Zeroed once, so that a last group's unused lanes hold values of earlier points or zeros.
    std::array<WideShadingPoints, kMaxBundlePaths / kWideLanes> groups{};
    for (std::size_t i = 0; i < count; ++i) {
        paths.set(i, rays[i], PixelSampler(pixelKey, firstSampleIndex + static_cast<std::uint32_t>(i)));
        active[i] = static_cast<std::uint8_t>(i);
    }
    const auto finish = [&](std::size_t i) { results[i] = paths.items[i].result; };
    const auto traceShadowRay = [&](PathState& path, const Vec3f& origin, const Vec3f& direction, float tMax,
                                    const Rgb& unoccluded) {
        ++counts.shadow;
        if (!m_scene.occluded(origin, direction, tMax, path.ray.time)) path.result.radiance += unoccluded;
    };

    std::size_t activeCount = count;
    // Every path still going is at the same depth: they advance one shading point a round.
    for (int depth = 0; activeCount > 0; ++depth) {
        std::size_t kept = 0, wideCount = 0;
        // Takes path i through the shading point `hit`, or queues it for the wide kernel.
        // Inlined at both calls below: a call here would cost more than the copy it saves.
        const auto arriveAt = [&](std::size_t i, const std::optional<Hit>& hit) __attribute__((always_inline)) {
            PathState& path = paths.items[i];
            ++counts.closest;
            const SurfaceShading* shading = arrive(path, hit, depth);
            if (!shading) {
                finish(i);
                return;
            }
            if (m_wideLights && shading->diffuse) {
                const Rgb albedo = diffuseAlbedo(*shading, *hit);
                if (depth == 0) path.result.albedo = albedo;
                WideShadingPoints& points = groups[wideCount / kWideLanes];
                const std::size_t lane = wideCount % kWideLanes;
                wide[wideCount++] = static_cast<std::uint8_t>(i);
                points.px[lane] = hit->position.x;
                points.py[lane] = hit->position.y;
                points.pz[lane] = hit->position.z;
                points.coordinateScale[lane] = hit->coordinateScale;
                points.ngx[lane] = hit->geometricNormal.x;
                points.ngy[lane] = hit->geometricNormal.y;
                points.ngz[lane] = hit->geometricNormal.z;
                points.nsx[lane] = hit->shadingNormal.x;
                points.nsy[lane] = hit->shadingNormal.y;
                points.nsz[lane] = hit->shadingNormal.z;
                points.wox[lane] = -path.ray.direction.x;
                points.woy[lane] = -path.ray.direction.y;
                points.woz[lane] = -path.ray.direction.z;
                points.albedoR[lane] = albedo.x;
                points.albedoG[lane] = albedo.y;
                points.albedoB[lane] = albedo.z;
                points.throughputR[lane] = path.throughput.x;
                points.throughputG[lane] = path.throughput.y;
                points.throughputB[lane] = path.throughput.z;
                points.sampleIndex[lane] = path.sampler.sampleIndex();
                return;
            }
            const Bsdf bsdf = shading->bsdfAt([&] { return m_scene.textureCoordinates(*hit); });
            if (depth == 0) path.result.albedo = bsdf.albedo();
            bool continues = false;
            if (const auto shadowRay = shade(path, *hit, depth, bsdf, shading->dielectric, continues))
                traceShadowRay(path, shadowRay->origin, shadowRay->direction, shadowRay->tMax, shadowRay->unoccluded);
            if (continues) {
                active[kept++] = static_cast<std::uint8_t>(i);
            } else {
                finish(i);
            }
        };
        // The hit is passed on where it was made: the camera rays' from the caller, the others'
        // as intersect() returns them, without a copy.
        for (std::size_t k = 0; k < activeCount; ++k) {
            const std::size_t i = active[k];
            if (depth == 0)
                arriveAt(i, firstHits[i]);
            else
                arriveAt(i, m_scene.intersect(paths.items[i].ray, 0.0f, kInfinity));
        }
        for (std::size_t group = 0; group * kWideLanes < wideCount; ++group) {
            const WideShadingPoints& points = groups[group];
            WideShadingResults shaded;
            shadeDiffuseWide(*m_wideLights, pixelKey, depth, m_settings.russianRouletteStartDepth, points, shaded);
            const std::size_t lanes = std::min<std::size_t>(kWideLanes, wideCount - group * kWideLanes);
            for (std::size_t lane = 0; lane < lanes; ++lane) {
                const std::size_t i = wide[group * kWideLanes + lane];
                PathState& path = paths.items[i];
                if (shaded.hasShadowRay[lane])
                    traceShadowRay(path,
                                   {shaded.shadowOriginX[lane], shaded.shadowOriginY[lane], shaded.shadowOriginZ[lane]},
                                   {shaded.shadowDirectionX[lane], shaded.shadowDirectionY[lane],
                                    shaded.shadowDirectionZ[lane]},
                                   shaded.shadowTMax[lane],
                                   {shaded.unoccludedR[lane], shaded.unoccludedG[lane], shaded.unoccludedB[lane]});
                if (!shaded.continues[lane]) {
                    finish(i);
                    continue;
                }
                path.throughput = {shaded.throughputR[lane], shaded.throughputG[lane], shaded.throughputB[lane]};
                path.rayIsDelta = false;
                path.rayBsdfPdf = shaded.bsdfPdf[lane];
                path.rayOrigin = {points.px[lane], points.py[lane], points.pz[lane]};
                path.rayNormal = {shaded.lightSideX[lane], shaded.lightSideY[lane], shaded.lightSideZ[lane]};
                path.ray = {{shaded.originX[lane], shaded.originY[lane], shaded.originZ[lane]},
                            {shaded.directionX[lane], shaded.directionY[lane], shaded.directionZ[lane]},
                            path.ray.time};
                active[kept++] = static_cast<std::uint8_t>(i);
            }
        }
        activeCount = kept;
    }
}

const SurfaceShading* PathTracer::arrive(PathState& path, const std::optional<Hit>& hit, int depth) const {
    if (!hit) {
        const Rgb background = m_lights.environmentRadiance(path.ray.direction);
        if (!isBlack(background)) {
            const float weight = path.rayIsDelta ? 1.0f
                                                 : powerHeuristic(path.rayBsdfPdf,
                                                                  m_lights.pdfEnvironment(path.rayOrigin, path.rayNormal,
                                                                                          path.ray.direction));
            path.result.radiance += hadamard(path.throughput, background) * weight;
        }
        return nullptr;
    }

    const SurfaceShading& shading = m_materials.shading(hit->instance, hit->materialSlot);
    if (depth == 0) {
        path.result.distance = hit->t;
        path.result.normal = hit->shadingNormal;
    }

    if (const EmissiveMaterial* emitter = shading.emitter) {
        if (emitter->twoSided || dot(path.ray.direction, hit->geometricNormal) < 0.0f) {
            float weight = 1.0f;
            if (!path.rayIsDelta) {
                // A triangle that is not a light (e.g. of an emitter that moves during the
                // shutter, which next-event estimation leaves out) has no competing
                // strategy: BSDF sampling alone finds it, with weight 1.
                const auto light = m_lights.findAreaLight(static_cast<std::uint32_t>(hit->instance), hit->primitive);
                if (light)
                    weight = powerHeuristic(path.rayBsdfPdf,
                                            m_lights.pdfAreaLight(*light, path.rayOrigin, path.rayNormal, hit->position));
            }
            path.result.radiance += hadamard(path.throughput, emitter->radiance) * weight;
        }
        return nullptr;  // emitters reflect nothing
    }
    if (depth > m_settings.maxDepth) return nullptr;
    return &shading;
}

Rgb PathTracer::diffuseAlbedo(const SurfaceShading& shading, const Hit& hit) const {
    if (shading.uniformBsdf) return std::get<DiffuseBsdf>(shading.uniformBsdf->variant()).albedo();
    return std::get<DiffuseBsdf>(shading.bsdfAt([&] { return m_scene.textureCoordinates(hit); }).variant()).albedo();
}

std::optional<PathTracer::ShadowRay> PathTracer::shade(PathState& path, const Hit& hit, int depth, const Bsdf& bsdf,
                                                       bool dielectric, bool& continues) const {
    continues = false;
    const BsdfFlags flags = bsdf.flags();
    // This shading point's sampler slots, each request at its own fixed slot so that the
    // requests a point skips (no light sampling for specular BSDFs, no lobe choice for
    // single-lobe ones, no roulette before its depth) cost nothing and shift nothing.
    const std::uint32_t slots = firstSlotOfShadingPoint(depth);
    PixelSampler& sampler = path.sampler;

    // Opaque surfaces are two-sided: shade the side the ray arrived from. Glass keeps its
    // normals, since which side is inside decides the direction of refraction.
    const Vec3f wo = -path.ray.direction;
    Vec3f ng = hit.geometricNormal, ns = hit.shadingNormal;
    if (!dielectric && dot(wo, ng) < 0.0f) {
        ng = -ng;
        ns = -ns;
    }
    const Frame frame = Frame::fromNormal(ns);
    const Vec3f woLocal = frame.toLocal(wo);
    const bool woAbove = dot(wo, ng) > 0.0f;
    // Non-delta lobes only reflect (see `reflects` below): light sampling may skip every
    // light below the horizon of the side wo is on.
    const Vec3f lightSide = woAbove ? ng : -ng;

    // This point's two samples are independent: a light sample, whose shadow ray decides
    // what it adds, and a BSDF sample, which continues the path. Both are worked out before
    // the shadow ray is traced, so that the processor computes the continuation while the
    // light sample's square roots and divisions are still in flight, rather than after
    // Embree returns.
    std::optional<ShadowRay> shadowRay;
    // Next-event estimation: one light sample, unless the BSDF is purely specular.
    if (flags.hasNonDelta) {
        sampler.setDimension(slots + kLightSlot);
        if (const auto sample = m_lights.sample(hit.position, lightSide, sampler.next2D())) {
            const Vec3f wiLocal = frame.toLocal(sample->wi);
            const Rgb f = bsdf.eval(woLocal, wiLocal);
            // Light must arrive on the geometric side the BSDF reflects to; the shading
            // normal alone would let light leak through thin walls.
            const bool reflects = (dot(sample->wi, ng) > 0.0f) == woAbove;
            if (!isBlack(f) && reflects) {
                const Vec3f origin = offsetRayOrigin(hit.position, ng, sample->wi, hit.coordinateScale);
                const Vec3f target =
                    shadowRayTarget(sample->lightPoint, sample->lightNormal, sample->wi, sample->lightCoordinateScale);
                constexpr float tMax = 1.0f - kShadowRayShortening;
                const float weight =
                    sample->isDelta ? 1.0f : powerHeuristic(sample->pdf, bsdf.pdf(woLocal, wiLocal));
                shadowRay = ShadowRay{origin, target - origin, tMax,
                                      hadamard(path.throughput, hadamard(f, sample->radiance)) * (weight / sample->pdf)};
            }
        }
    }

    // The direction that continues the path, sampled from the BSDF.
    float uLobe = 0.0f;
    if (flags.usesLobeSample) {
        sampler.setDimension(slots + kLobeSlot);
        uLobe = sampler.next1D();
    }
    sampler.setDimension(slots + kDirectionSlot);
    const Vec2f uDirection = sampler.next2D();
    const std::optional<BsdfSample> scattered = bsdf.sample(woLocal, uLobe, uDirection);
    // Not renormalized: the frame is orthonormal and wi unit to a few ulp, and nothing
    // downstream needs more (a square root and a division on every bounce's critical path).
    const Vec3f wi = scattered ? frame.toWorld(scattered->wi) : Vec3f{};

    if (!scattered || isBlack(scattered->weight)) return shadowRay;
    // A reflection that the shading normal sends below the geometric surface (or a
    // refraction that stays above it) would start inside the object: end the path.
    if (((dot(wi, ng) > 0.0f) == woAbove) == scattered->isTransmission) return shadowRay;
    path.throughput = hadamard(path.throughput, scattered->weight);
    path.rayIsDelta = scattered->isDelta;
    path.rayBsdfPdf = scattered->pdf;
    path.rayOrigin = hit.position;
    path.rayNormal = lightSide;
    path.ray = {offsetRayOrigin(hit.position, ng, wi, hit.coordinateScale), wi, path.ray.time};

    // Russian roulette: paths that carry little keep going with probability equal to their
    // throughput, and are reweighted, so the estimate stays unbiased.
    if (depth >= m_settings.russianRouletteStartDepth) {
        sampler.setDimension(slots + kRouletteSlot);
        const float uRoulette = sampler.next1D();
        const float survive = std::min(1.0f, maxComponent(path.throughput));
        if (uRoulette >= survive) return shadowRay;
        path.throughput *= 1.0f / survive;
    }
    continues = true;
    return shadowRay;
}

}  // namespace versor
