#include "renderer/render/frame_renderer.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <mutex>
#include <optional>
#include <span>
#include <vector>

#include "renderer/core/denormals_flushed_to_zero.h"
#include "renderer/core/error.h"
#include "renderer/core/seconds_since.h"
#include "renderer/film/convergence.h"
#include "renderer/render/motion_vectors.h"
#include "renderer/render/sampling_rounds.h"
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

// One thread's work on a tile, pixel by pixel: the camera rays of a bundle of a pixel's samples,
// their first hits as Embree packets, the bundle's paths, and their samples into the film. A
// pixel's camera rays start together and point alike, so they are traced as packets, and their
// paths advance together as bundles.
class TileRenderer {
public:
    TileRenderer(const RenderWorld& world, const Camera& camera, const PathTracer& tracer,
                 const FrameRenderOptions& options, Film& film)
        : m_world(world), m_camera(camera), m_tracer(tracer), m_options(options), m_film(film),
          m_thinLens(camera.lens().apertureRadius > 0.0) {}

    // Brings every pixel of the tile that is active (all of them without `active`) from the
    // samples it has to `end`.
    void render(const Tile& tile, std::uint32_t end, const std::vector<std::uint8_t>* active) {
        const DenormalsFlushedToZero flushed;
        for (int y = tile.y0; y < tile.y1; ++y)
            for (int x = tile.x0; x < tile.x1; ++x) {
                if (active && !(*active)[std::size_t(y) * std::size_t(m_film.width()) + std::size_t(x)]) continue;
                // The pixel is hashed once; each sample's sampler only adds its index.
                const std::uint64_t pixelKey = PixelSampler::pixelKey(
                    m_options.seed, m_options.frame, static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y));
                for (std::uint32_t first = m_film.samplesTaken(x, y); first < end; first += kBundle)
                    renderBundle(x, y, pixelKey, first, std::min(kBundle, end - first));
            }
    }

    /// The rays this renderer traced so far.
    const RayCounts& rays() const { return m_rays; }

private:
    // Samples first .. first + count - 1 of pixel (x, y).
    void renderBundle(int x, int y, std::uint64_t pixelKey, std::uint32_t first, std::uint32_t count) {
        for (std::uint32_t k = 0; k < count; ++k) m_bundle[k] = cameraRay(x, y, PixelSampler(pixelKey, first + k), k);
        for (std::uint32_t packet = 0; packet < count; packet += kPacket) {
            const std::uint32_t rays = std::min(kPacket, count - packet);
            m_world.geometry().intersectCoherent(std::span(m_bundle).subspan(packet, rays),
                                                 std::span(m_firstHits).subspan(packet, rays),
                                                 RayKey{pixelKey, first + packet, 0});
        }
        // The paths set the slot of each of their requests (kFirstPathSlot on).
        m_tracer.traceBundle(std::span(m_bundle).first(count), std::span(m_firstHits).first(count), pixelKey, first,
                             std::span(m_paths).first(count), m_rays);
        for (std::uint32_t k = 0; k < count; ++k) {
            FilmSample sample = filmSample(m_paths[k], m_cameraRays[k]);
            // From the first hit itself, which the path reports as a miss where the camera sees
            // the background through a shadow catcher.
            if (m_options.aovs.motion && sample.depth != kFilmMissDepth)
                sample.motion = m_options.motionVectors->at(*m_firstHits[k]);
            m_film.addSample(x, y, sample);
        }
    }

    // Camera ray k of the bundle, drawn with `sampler`: the position in the pixel (a box filter),
    // the lens, the shutter time, slots 0, 1, 2 in this order (kPixelSlot, kLensSlot,
    // kTimeSlot). A pinhole camera ignores the lens sample, so it is not drawn; each request
    // sets its slot, so skipping one changes no other number.
    Ray cameraRay(int x, int y, PixelSampler sampler, std::uint32_t k) {
        const Vec2f jitter = sampler.next2D();
        Vec2f lens{0.5f, 0.5f};
        if (m_thinLens) {
            sampler.setDimension(kLensSlot);
            lens = sampler.next2D();
        }
        sampler.setDimension(kTimeSlot);
        const float time = m_options.motionBlur ? sampler.next1D() : 0.0f;
        m_cameraRays[k] = m_camera.generateRay({x + double(jitter.x), y + double(jitter.y)}, lens, time);
        return {m_cameraRays[k].origin, m_cameraRays[k].direction, time};
    }

    static FilmSample filmSample(const PathResult& path, const CameraRay& cameraRay) {
        const bool miss = path.distance == kFilmMissDepth;
        FilmSample sample;
        sample.radiance = path.radiance;
        sample.alpha = miss ? 0.0f : 1.0f;
        sample.albedo = path.albedo;
        sample.normal = path.normal;
        sample.depth = miss ? kFilmMissDepth : path.distance * cameraRay.depthPerUnitDistance;
        sample.catcher = path.catcher;
        return sample;
    }

    const RenderWorld& m_world;
    const Camera& m_camera;
    const PathTracer& m_tracer;
    const FrameRenderOptions& m_options;
    Film& m_film;
    const bool m_thinLens;
    RayCounts m_rays;
    std::array<CameraRay, kBundle> m_cameraRays{};
    std::array<Ray, kBundle> m_bundle{};
    std::array<std::optional<Hit>, kBundle> m_firstHits{};
    std::array<PathResult, kBundle> m_paths{};
};

// Whether a round adding `samples` to each of `activePixels` would end past the time limit, at
// the pace of the samples taken so far in `elapsed` seconds (the frame's setup included, so the
// pace errs on the slow side).
bool wouldPassTheLimit(double elapsed, const Film& film, std::uint64_t activePixels, std::uint32_t samples,
                       const FrameRenderOptions& options) {
    std::uint64_t taken = 0;
    for (int y = 0; y < film.height(); ++y)
        for (int x = 0; x < film.width(); ++x) taken += film.samplesTaken(x, y);
    const double secondsPerSample = elapsed / double(std::max<std::uint64_t>(taken, 1));
    return elapsed + secondsPerSample * double(activePixels) * double(samples) > options.timeLimitSeconds;
}

}  // namespace

std::optional<RenderedFrame> renderFrame(const RenderWorld& world, const Camera& camera,
                                         const FrameRenderOptions& options) {
    if (options.aovs.motion && !options.motionVectors)
        throw Error("rendering a frame with the motion AOV needs the frame's motion vectors (FrameRenderOptions)");
    const auto start = std::chrono::steady_clock::now();
    const LightSampler lights(world.gatherLights());
    PathTracerSettings settings = options.pathTracer;
    settings.pixelSpreadAngle = static_cast<float>(camera.pixelSpreadAngle());
    settings.pixelWidthAtCamera = static_cast<float>(camera.pixelWidthAtCamera());
    const PathTracer tracer(world.geometry(), world.materials(), lights, settings);
    FilmOptions filmOptions = options.aovs;
    filmOptions.shadowCatcher = world.materials().hasShadowCatcher();
    const bool adaptive = options.adaptive.enabled();
    if (adaptive) filmOptions.halves = filmOptions.sampleCount = true;
    Film film(camera.width(), camera.height(), filmOptions);

    // One round of every sample without adaptive sampling or a time limit: the pixels' bundles,
    // and so the image, are what they always were.
    const auto spp = static_cast<std::uint32_t>(options.samplesPerPixel);
    const bool timeLimited = options.timeLimitSeconds > 0;
    const std::vector<std::uint32_t> roundEnds =
        adaptive || timeLimited
            ? samplingRoundEnds(static_cast<std::uint32_t>(options.adaptive.minSamples(options.samplesPerPixel)), spp)
            : std::vector<std::uint32_t>{spp};
    std::vector<std::uint8_t> active;
    if (adaptive) active.assign(std::size_t(camera.width()) * std::size_t(camera.height()), 1);

    const std::vector<Tile> tiles = makeTiles(camera.width(), camera.height(), kTileSize);
    const int allTiles = static_cast<int>(tiles.size() * roundEnds.size());
    std::mutex countsMutex;
    RayCounts rays;
    TileRunOptions run;
    run.threads = options.threads;
    run.cancel = options.cancel;
    FrameStatistics statistics;
    statistics.samplesPerPixel = options.samplesPerPixel;
    std::uint64_t activePixels = std::uint64_t(camera.width()) * std::uint64_t(camera.height());
    for (std::size_t round = 0; round < roundEnds.size(); ++round) {
        if (round > 0 && timeLimited &&
            wouldPassTheLimit(secondsSince(start), film, activePixels, roundEnds[round] - roundEnds[round - 1],
                              options)) {
            statistics.samplesPerPixel = static_cast<int>(roundEnds[round - 1]);
            statistics.timeLimited = true;
            if (options.progress) options.progress(allTiles, allTiles);
            break;
        }
        const int tilesBefore = static_cast<int>(round * tiles.size());
        if (options.progress) run.progress = [&](int done, int) { options.progress(tilesBefore + done, allTiles); };
        const bool complete = runTiles(tiles, run, [&](const Tile& tile) {
            TileRenderer renderer(world, camera, tracer, options, film);
            renderer.render(tile, roundEnds[round], adaptive ? &active : nullptr);
            std::lock_guard lock(countsMutex);
            rays += renderer.rays();
        });
        if (!complete) return std::nullopt;
        const bool lastRound = round + 1 == roundEnds.size();
        if (adaptive && !lastRound) activePixels = stopConvergedPixels(film, options.adaptive.noiseThreshold, active);
        if (activePixels == 0) {
            if (options.progress) options.progress(allTiles, allTiles);
            break;
        }
    }

    statistics.renderSeconds = secondsSince(start);
    for (int y = 0; y < camera.height(); ++y)
        for (int x = 0; x < camera.width(); ++x) statistics.samples += film.samplesTaken(x, y);
    statistics.rays = rays;
    statistics.nonFiniteSamples = film.nonFiniteSampleCount();
    statistics.threads = resolveThreadCount(options.threads);
    return RenderedFrame{std::move(film), statistics};
}

}  // namespace versor
