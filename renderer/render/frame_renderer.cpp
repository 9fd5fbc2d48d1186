#include "renderer/render/frame_renderer.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <mutex>
#include <optional>
#include <span>

#include "renderer/core/denormals_flushed_to_zero.h"
#include "renderer/render/tile_scheduler.h"
#include "renderer/sampling/pixel_sampler.h"

namespace versor {

namespace {

// Camera rays per packet: one AVX-512 packet, two AVX2 ones.
constexpr std::uint32_t kPacket = 16;
static_assert(kPacket <= InstancedScene::kMaxCoherentRays);
// Paths traced together (PathTracer::traceBundle): enough that their diffuse shading points
// fill most of the eight-lane groups at every depth, as paths end.
constexpr std::uint32_t kBundle = PathTracer::kMaxBundlePaths;

}  // namespace

std::optional<RenderedFrame> renderFrame(const RenderWorld& world, const Camera& camera,
                                         const FrameRenderOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    const LightSampler lights(world.gatherLights());
    const PathTracer tracer(world.geometry(), world.materials(), lights, options.pathTracer);
    Film film(camera.width(), camera.height(), options.aovs);

    std::mutex countsMutex;
    RayCounts rays;
    TileRunOptions run;
    run.threads = options.threads;
    run.cancel = options.cancel;
    run.progress = options.progress;
    const auto spp = static_cast<std::uint32_t>(options.samplesPerPixel);
    const bool thinLens = camera.lens().apertureRadius > 0.0;

    const bool complete = runTiles(makeTiles(camera.width(), camera.height(), kTileSize), run, [&](const Tile& tile) {
        const DenormalsFlushedToZero flushed;
        RayCounts tileRays;
        std::array<CameraRay, kBundle> cameraRays{};
        std::array<Ray, kBundle> bundle{};
        std::array<std::optional<Hit>, kBundle> firstHits{};
        std::array<PathResult, kBundle> paths{};
        for (int y = tile.y0; y < tile.y1; ++y) {
            for (int x = tile.x0; x < tile.x1; ++x) {
                // The pixel is hashed once; each sample's sampler only adds its index.
                const std::uint64_t pixelKey = PixelSampler::pixelKey(options.seed, options.frame,
                                                                      static_cast<std::uint32_t>(x),
                                                                      static_cast<std::uint32_t>(y));
                // A pixel's camera rays start together and point alike: they are traced as
                // Embree packets, and their paths advance together as bundles.
                for (std::uint32_t first = 0; first < spp; first += kBundle) {
                    const std::uint32_t count = std::min(kBundle, spp - first);
                    for (std::uint32_t k = 0; k < count; ++k) {
                        PixelSampler sampler(pixelKey, first + k);
                        // The position in the pixel (a box filter), the lens, the shutter time:
                        // slots 0, 1, 2 in this order (kPixelSlot, kLensSlot, kTimeSlot). A
                        // pinhole camera ignores the lens sample, so it is not drawn; each
                        // request sets its slot, so skipping one changes no other number.
                        const Vec2f jitter = sampler.next2D();
                        Vec2f lens{0.5f, 0.5f};
                        if (thinLens) {
                            sampler.setDimension(kLensSlot);
                            lens = sampler.next2D();
                        }
                        sampler.setDimension(kTimeSlot);
                        const float time = options.motionBlur ? sampler.next1D() : 0.0f;
                        cameraRays[k] = camera.generateRay({x + double(jitter.x), y + double(jitter.y)}, lens, time);
                        bundle[k] = {cameraRays[k].origin, cameraRays[k].direction, time};
                    }
                    for (std::uint32_t packet = 0; packet < count; packet += kPacket) {
                        const std::uint32_t rays = std::min(kPacket, count - packet);
                        world.geometry().intersectCoherent(std::span(bundle).subspan(packet, rays),
                                                           std::span(firstHits).subspan(packet, rays));
                    }
                    // The paths set the slot of each of their requests (kFirstPathSlot on).
                    tracer.traceBundle(std::span(bundle).first(count), std::span(firstHits).first(count), pixelKey,
                                       first, std::span(paths).first(count), tileRays);
                    for (std::uint32_t k = 0; k < count; ++k) {
                        const PathResult& path = paths[k];
                        FilmSample sample;
                        sample.radiance = path.radiance;
                        sample.alpha = path.distance == kFilmMissDepth ? 0.0f : 1.0f;
                        sample.albedo = path.albedo;
                        sample.normal = path.normal;
                        sample.depth = path.distance == kFilmMissDepth
                                           ? kFilmMissDepth
                                           : path.distance * cameraRays[k].depthPerUnitDistance;
                        film.addSample(x, y, sample);
                    }
                }
            }
        }
        std::lock_guard lock(countsMutex);
        rays += tileRays;
    });
    if (!complete) return std::nullopt;

    FrameStatistics statistics;
    statistics.renderSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    statistics.samples = std::uint64_t(camera.width()) * std::uint64_t(camera.height()) * spp;
    statistics.rays = rays;
    statistics.nonFiniteSamples = film.nonFiniteSampleCount();
    statistics.threads = resolveThreadCount(options.threads);
    return RenderedFrame{std::move(film), statistics};
}

}  // namespace versor
