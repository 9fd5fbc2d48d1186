#include "renderer/integrator/path_tracer.h"

#include <algorithm>
#include <limits>
#include <optional>

#include "renderer/geometry/ray_offset.h"
#include "renderer/math/frame.h"

namespace versor {

namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();
// Shadow rays stop this fraction short of the light point, so they do not hit the emitter
// they aim at (pbrt's ShadowEpsilon).
constexpr float kShadowRayShortening = 1e-4f;

// Veach's power heuristic (beta = 2) for the strategy with density `a` against one with `b`.
float powerHeuristic(float a, float b) {
    const float a2 = a * a, b2 = b * b;
    if (a2 == kInfinity) return 1.0f;
    return a2 + b2 > 0.0f ? a2 / (a2 + b2) : 0.0f;
}

float maxComponent(const Rgb& c) { return std::max({c.x, c.y, c.z}); }

// A light sample that the BSDF reflects, its shadow ray not yet traced.
struct ShadowRay {
    Vec3f origin, direction;
    float tMax;
    // What the sample adds to the path's radiance if nothing blocks the ray: throughput,
    // BSDF, light and MIS weight over the density.
    Rgb unoccluded;
};

// The kSlotsPerShadingPoint slots of one shading point: the light choice and the point on the
// light (one 2D sample, see LightSampler::sample), the BSDF's lobe choice (1D) and direction
// (2D), the roulette (1D).
constexpr std::uint32_t kLightSlot = 0;
constexpr std::uint32_t kLobeSlot = 1;
constexpr std::uint32_t kDirectionSlot = 2;
constexpr std::uint32_t kRouletteSlot = 3;
static_assert(kRouletteSlot + 1 == kSlotsPerShadingPoint);

}  // namespace

PathTracer::PathTracer(const InstancedScene& scene, const SurfaceMaterials& materials, const LightSampler& lights,
                       PathTracerSettings settings)
    : m_scene(scene), m_materials(materials), m_lights(lights), m_settings(settings) {}

PathResult PathTracer::trace(const Ray& cameraRay, PixelSampler& sampler, RayCounts& counts) const {
    return trace(cameraRay, m_scene.intersect(cameraRay, 0.0f, kInfinity), sampler, counts);
}

PathResult PathTracer::trace(const Ray& cameraRay, const std::optional<Hit>& firstHit, PixelSampler& sampler,
                             RayCounts& counts) const {
    PathResult result;
    Rgb radiance{0, 0, 0};
    Rgb throughput{1, 1, 1};
    Ray ray = cameraRay;
    // How the current ray was chosen, for weighting the light it finds against light sampling.
    bool rayIsDelta = true;  // the camera ray: no light-sampling strategy competes with it
    float rayBsdfPdf = 0.0f;
    Vec3f rayOrigin = cameraRay.origin;
    Vec3f rayNormal;  // the receiver normal light sampling used at rayOrigin

    for (int depth = 0;; ++depth) {
        // This shading point's sampler slots, each request at its own fixed slot so that the
        // requests a point skips (no light sampling for specular BSDFs, no lobe choice for
        // single-lobe ones, no roulette before its depth) cost nothing and shift nothing.
        const std::uint32_t slots = kFirstPathSlot + static_cast<std::uint32_t>(depth) * kSlotsPerShadingPoint;
        const std::optional<Hit> hit = depth == 0 ? firstHit : m_scene.intersect(ray, 0.0f, kInfinity);
        ++counts.closest;

        if (!hit) {
            const Rgb background = m_lights.environmentRadiance(ray.direction);
            if (!isBlack(background)) {
                const float weight =
                    rayIsDelta ? 1.0f
                               : powerHeuristic(rayBsdfPdf, m_lights.pdfEnvironment(rayOrigin, rayNormal, ray.direction));
                radiance += hadamard(throughput, background) * weight;
            }
            break;
        }

        const Vec3f wo = -ray.direction;
        const SurfaceShading& shading = m_materials.shading(hit->instance, hit->materialSlot);
        if (depth == 0) {
            result.distance = hit->t;
            result.normal = hit->shadingNormal;
        }

        if (const EmissiveMaterial* emitter = shading.emitter) {
            if (emitter->twoSided || dot(wo, hit->geometricNormal) > 0.0f) {
                float weight = 1.0f;
                if (!rayIsDelta) {
                    // A triangle that is not a light (e.g. of an emitter that moves during the
                    // shutter, which next-event estimation leaves out) has no competing
                    // strategy: BSDF sampling alone finds it, with weight 1.
                    const auto light = m_lights.findAreaLight(static_cast<std::uint32_t>(hit->instance), hit->primitive);
                    if (light)
                        weight = powerHeuristic(rayBsdfPdf,
                                                m_lights.pdfAreaLight(*light, rayOrigin, rayNormal, hit->position));
                }
                radiance += hadamard(throughput, emitter->radiance) * weight;
            }
            break;  // emitters reflect nothing
        }
        if (depth > m_settings.maxDepth) break;

        const Bsdf bsdf = shading.bsdfAt([&] { return m_scene.textureCoordinates(*hit); });
        const BsdfFlags flags = bsdf.flags();
        if (depth == 0) result.albedo = bsdf.albedo();

        // Opaque surfaces are two-sided: shade the side the ray arrived from. Glass keeps its
        // normals, since which side is inside decides the direction of refraction.
        Vec3f ng = hit->geometricNormal, ns = hit->shadingNormal;
        if (!shading.dielectric && dot(wo, ng) < 0.0f) {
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
            if (const auto sample = m_lights.sample(hit->position, lightSide, sampler.next2D())) {
                const Vec3f wiLocal = frame.toLocal(sample->wi);
                const Rgb f = bsdf.eval(woLocal, wiLocal);
                // Light must arrive on the geometric side the BSDF reflects to; the shading
                // normal alone would let light leak through thin walls.
                const bool reflects = (dot(sample->wi, ng) > 0.0f) == woAbove;
                if (!isBlack(f) && reflects) {
                    const Vec3f origin = offsetRayOrigin(hit->position, ng, sample->wi);
                    const float tMax = length(sample->lightPoint - origin) * (1.0f - kShadowRayShortening);
                    const float weight =
                        sample->isDelta ? 1.0f : powerHeuristic(sample->pdf, bsdf.pdf(woLocal, wiLocal));
                    shadowRay = ShadowRay{origin, sample->wi, tMax,
                                          hadamard(throughput, hadamard(f, sample->radiance)) * (weight / sample->pdf)};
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

        if (shadowRay) {
            ++counts.shadow;
            if (!m_scene.occluded(shadowRay->origin, shadowRay->direction, shadowRay->tMax, ray.time))
                radiance += shadowRay->unoccluded;
        }

        if (!scattered || isBlack(scattered->weight)) break;
        // A reflection that the shading normal sends below the geometric surface (or a
        // refraction that stays above it) would start inside the object: end the path.
        if (((dot(wi, ng) > 0.0f) == woAbove) == scattered->isTransmission) break;
        throughput = hadamard(throughput, scattered->weight);
        rayIsDelta = scattered->isDelta;
        rayBsdfPdf = scattered->pdf;
        rayOrigin = hit->position;
        rayNormal = lightSide;
        ray = {offsetRayOrigin(hit->position, ng, wi), wi, ray.time};

        // Russian roulette: paths that carry little keep going with probability equal to their
        // throughput, and are reweighted, so the estimate stays unbiased.
        if (depth >= m_settings.russianRouletteStartDepth) {
            sampler.setDimension(slots + kRouletteSlot);
            const float uRoulette = sampler.next1D();
            const float survive = std::min(1.0f, maxComponent(throughput));
            if (uRoulette >= survive) break;
            throughput *= 1.0f / survive;
        }
    }
    result.radiance = radiance;
    return result;
}

}  // namespace versor
