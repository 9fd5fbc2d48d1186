// The render benchmark (issue 3): how fast Versor renders, and how close its ray tracing comes
// to raw Embree on the same rays. For each scene (the Cornell box; the same room around a
// generated 1M-triangle torus knot) it
//   1. renders the frame while recording (a block sample of) the rays the renderer hands to
//      Embree (render_ray_recorder.h);
//   2. in each of --renders rounds, renders the frame with renderFrame on a fixed number of
//      threads (samples/s and closest/shadow rays/s from FrameStatistics), then replays the
//      recorded rays through raw rtcIntersect1 / rtcOccluded1 on the same committed scene and
//      thread count (render_embree_replay.h);
//   3. prints renderer rays/s, raw Embree rays/s and their ratio, per kind and in total.
// Not a test: ctest never runs it. See README.md, "render_benchmark".
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include "benchmarks/render_dense_mesh.h"
#include "benchmarks/render_embree_replay.h"
#include "benchmarks/render_ray_recorder.h"
#include "renderer/core/error.h"
#include "renderer/render/frame_renderer.h"
#include "renderer/render/render_world.h"
#include "renderer/render/scene_renderer.h"
#include "renderer/scene/scene_loader.h"

namespace {

using namespace versor;
using namespace versor::bench;

struct Options {
    std::string cornellPath = VERSOR_SOURCE_DIR "/scenes/cornell-box.json";
    std::string densePath = VERSOR_SOURCE_DIR "/scenes/bench/dense-mesh.json";
    bool skipCornell = false;
    bool skipDense = false;
    int threads = 2;
    int renders = 1;
    int passes = 5;
    std::size_t recordTarget = 2'000'000;
    int knotSegments = 4000;
    int knotSides = 125;
};

std::string perSecond(double value) { return fmt::format("{:8.2f} M/s", value / 1e6); }

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return values[values.size() / 2];
}

std::size_t materialIndex(const Scene& scene, const std::string& name) {
    for (std::size_t i = 0; i < scene.materials.size(); ++i)
        if (scene.materials[i].name == name) return i;
    throw Error(
        fmt::format("{}: the benchmark needs a material named \"{}\", and there is none", scene.sourcePath, name));
}

// The dense scene: the room of dense-mesh.json around the generated knot, tilted 30 degrees
// about x so that it is seen at every slant, centred in the box.
void addTorusKnot(Scene& scene, const Options& options) {
    MeshAsset asset;
    asset.source = "generated torus knot";
    asset.mesh = makeTorusKnotMesh(options.knotSegments, options.knotSides);
    asset.slotMaterials = {std::nullopt};
    scene.meshes.push_back(std::move(asset));
    SceneObject object;
    object.name = "torus knot";
    object.mesh = scene.meshes.size() - 1;
    object.slotMaterials = {materialIndex(scene, "white")};
    object.worldFromObject = AnimatedTransform::constant(
        TrsTransform{{0, 1, 0}, quaternionFromAxisAngleDegrees({1, 0, 0}, 30), {0.85, 0.85, 0.85}});
    scene.objects.push_back(std::move(object));
}

std::size_t triangleCount(const Scene& scene) {
    std::size_t count = 0;
    for (const SceneObject& object : scene.objects) count += scene.meshes[object.mesh].mesh.triangles.size();
    return count;
}

FrameRenderOptions frameOptions(const Scene& scene, const Options& options) {
    FrameRenderOptions frame;
    frame.samplesPerPixel = scene.output.samplesPerPixel;
    frame.seed = scene.render.seed;
    frame.threads = options.threads;
    frame.pathTracer = {scene.render.maxDepth, scene.render.russianRouletteStartDepth};
    frame.aovs = scene.output.aovs;
    return frame;
}

FrameStatistics renderOnce(const RenderWorld& world, const Camera& camera, const FrameRenderOptions& frame) {
    std::optional<RenderedFrame> rendered = renderFrame(world, camera, frame);
    if (!rendered) throw Error("render_benchmark: renderFrame was cancelled, yet nothing cancels it");
    return rendered->statistics;
}

std::size_t strideFor(std::uint64_t rays, const Options& options, std::size_t blockSize) {
    const std::uint64_t blocks = (rays + blockSize - 1) / blockSize;
    const std::uint64_t wanted = std::max<std::uint64_t>(1, options.recordTarget / blockSize);
    return static_cast<std::size_t>(std::max<std::uint64_t>(1, (blocks + wanted - 1) / wanted));
}

void printRow(const char* what, double renderer, double raw) {
    fmt::print("  {:<16} {:>14} {:>14} {:>10.3f}\n", what, perSecond(renderer), perSecond(raw), renderer / raw);
}

void benchmarkScene(Scene scene, const std::string& label, const Options& options) {
    const RenderWorld world(scene);
    const Camera camera = makeCamera(scene);
    const FrameRenderOptions frame = frameOptions(scene, options);
    fmt::print("{}: {}x{}, {} spp, max depth {}, {} triangles, {} threads, {}\n", label, scene.output.width,
               scene.output.height, frame.samplesPerPixel, scene.render.maxDepth, triangleCount(scene), options.threads,
               world.device().description());
    std::fflush(stdout);

    // The rays are recorded first (after an untimed render that counts them, for the recording
    // plan), so that every timed render can be followed at once by replays of its rays. The
    // machine's speed drifts (other tenants, clocks): a render and a replay timed a minute
    // apart would put that drift into their ratio, a render and the replays right after it
    // share it. Each round's ratio is computed on its own; the median round is reported.
    FrameStatistics stats = renderOnce(world, camera, frame);
    RecordingPlan plan;
    plan.closestStride = strideFor(stats.rays.closest, options, plan.blockSize);
    plan.shadowStride = strideFor(stats.rays.shadow, options, plan.blockSize);
    startRecording(plan);
    renderOnce(world, camera, frame);
    const RecordedRays recorded = stopRecording();
    if (!recorded.scene || recorded.closest.empty() || recorded.shadow.empty())
        throw Error(fmt::format("{}: recorded no closest or no shadow rays: nothing to replay", label));

    std::vector<double> seconds, cpuSeconds, closestSeconds, shadowSeconds;
    std::vector<double> closestCpuRatios, shadowCpuRatios, cpuRatios;
    ReplayTiming closest, shadow;
    for (int i = 0; i < options.renders; ++i) {
        const double cpuStart = processCpuSeconds();
        stats = renderOnce(world, camera, frame);
        const double renderCpu = processCpuSeconds() - cpuStart;
        cpuSeconds.push_back(renderCpu);
        seconds.push_back(stats.renderSeconds);
        closest = replayClosest(recorded.scene, recorded.closest, options.threads, options.passes, ReplayEntry::Embree);
        shadow = replayShadow(recorded.scene, recorded.shadow, options.threads, options.passes, ReplayEntry::Embree);
        closestSeconds.push_back(closest.medianSeconds);
        shadowSeconds.push_back(shadow.medianSeconds);
        // Raw Embree's CPU time for this frame's rays of each kind, at this round's rates.
        const double rawClosestCpu = double(stats.rays.closest) * closest.medianCpuSeconds / double(closest.rays);
        const double rawShadowCpu = double(stats.rays.shadow) * shadow.medianCpuSeconds / double(shadow.rays);
        closestCpuRatios.push_back(rawClosestCpu / renderCpu);
        shadowCpuRatios.push_back(rawShadowCpu / renderCpu);
        cpuRatios.push_back((rawClosestCpu + rawShadowCpu) / renderCpu);
    }
    const double renderSeconds = median(seconds), renderCpuSeconds = median(cpuSeconds);
    const ReplayTiming closestHook =
        replayClosest(recorded.scene, recorded.closest, options.threads, options.passes, ReplayEntry::Hook);
    const ReplayTiming shadowHook =
        replayShadow(recorded.scene, recorded.shadow, options.threads, options.passes, ReplayEntry::Hook);

    const double nClosest = double(stats.rays.closest), nShadow = double(stats.rays.shadow);
    const double rawClosest = double(closest.rays) / median(closestSeconds);
    const double rawShadow = double(shadow.rays) / median(shadowSeconds);
    // Raw Embree's time for this frame's rays, at the measured rate of each kind.
    const double rawFrameSeconds = nClosest / rawClosest + nShadow / rawShadow;
    fmt::print("  render {:.3f} s (median of {}; {} rays did not trace, {} samples not finite)\n", renderSeconds,
               options.renders, world.geometry().invalidRayCount(), stats.nonFiniteSamples);
    fmt::print("  {:<16} {:>14} {:>14} {:>10}\n", "", "renderer", "raw Embree", "ratio");
    fmt::print("  {:<16} {:>14}\n", "samples", perSecond(double(stats.samples) / renderSeconds));
    printRow("closest rays", nClosest / renderSeconds, rawClosest);
    printRow("shadow rays", nShadow / renderSeconds, rawShadow);
    printRow("all rays", (nClosest + nShadow) / renderSeconds, (nClosest + nShadow) / rawFrameSeconds);
    fmt::print(
        "  raw Embree = median over the rounds of the median of {} replays of {} of {} closest and {} of {} "
        "shadow rays (blocks of {}); replayed answers differing from the render's: {} closest, {} shadow\n",
        options.passes, recorded.closest.size(), recorded.closestSeen, recorded.shadow.size(), recorded.shadowSeen,
        plan.blockSize, closest.mismatches, shadow.mismatches);
    // The ratio in CPU time: the share of the render's CPU time raw Embree would need for the
    // frame's rays. Wall-time ratios swing when other processes share the cores; this less.
    const auto [lowest, highest] = std::minmax_element(cpuRatios.begin(), cpuRatios.end());
    fmt::print(
        "  ratio in CPU time (render {:.2f} CPU s): closest {:.3f}, shadow {:.3f}, all {:.3f} (medians of {} "
        "rounds of a render and its replays; all from {:.3f} to {:.3f})\n",
        renderCpuSeconds, median(closestCpuRatios), median(shadowCpuRatios), median(cpuRatios), cpuRatios.size(),
        *lowest, *highest);
    fmt::print(
        "  recording hooks when not recording: {:+.1f}% per closest ray, {:+.1f}% per shadow ray "
        "(replay through the hooks vs. direct)\n\n",
        100.0 * (closestHook.medianSeconds / closest.medianSeconds - 1.0),
        100.0 * (shadowHook.medianSeconds / shadow.medianSeconds - 1.0));
    std::fflush(stdout);
}

int run(const Options& options) {
    requireEmbreeFunctions();
    if (std::string(VERSOR_BUILD_TYPE) != "Release")
        fmt::print(stderr, "render_benchmark: warning: built as \"{}\", not Release: timings mean little\n",
                   VERSOR_BUILD_TYPE);
    if (!options.skipCornell) benchmarkScene(loadScene(options.cornellPath), options.cornellPath, options);
    if (!options.skipDense) {
        Scene dense = loadScene(options.densePath);
        addTorusKnot(dense, options);
        benchmarkScene(std::move(dense), options.densePath + " + torus knot", options);
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    Options options;
    CLI::App app("Versor render benchmark: renderer samples/s and rays/s against raw Embree on the same rays");
    app.add_option("--cornell", options.cornellPath, "The Cornell box scene");
    app.add_option("--dense", options.densePath, "The room the torus knot is added to");
    app.add_flag("--skip-cornell", options.skipCornell, "Do not benchmark the Cornell box");
    app.add_flag("--skip-dense", options.skipDense, "Do not benchmark the dense mesh");
    app.add_option("--threads", options.threads, "Threads of the render and of the replay")->check(CLI::Range(1, 4096));
    app.add_option("--renders", options.renders,
                   "Rounds per scene, each a timed render and the replays of its rays (medians are reported)")
        ->check(CLI::Range(1, 100));
    app.add_option("--passes", options.passes, "Timed replays per ray kind in each round (the median is the round's)")
        ->check(CLI::Range(1, 1000));
    app.add_option("--record", options.recordTarget, "About this many rays of each kind are recorded")
        ->check(CLI::Range(std::size_t{4096}, std::size_t{1} << 30));
    app.add_option("--knot-segments", options.knotSegments, "Rings along the knot")->check(CLI::Range(3, 1 << 20));
    app.add_option("--knot-sides", options.knotSides, "Vertices around each ring")->check(CLI::Range(3, 1 << 16));
    CLI11_PARSE(app, argc, argv);
    try {
        return run(options);
    } catch (const std::exception& e) {
        fmt::print(stderr, "render_benchmark: error: {}\n", e.what());
        return 1;
    }
}
