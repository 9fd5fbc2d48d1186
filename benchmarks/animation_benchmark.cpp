// The animation benchmark (issue 4): what moving every object costs per frame next to rendering
// it, and what instancing saves in memory. A grid of 100 instances of one 1M-triangle mesh, each
// turning on its own, is rendered for 48 frames by renderSequence, exactly as `versor render`
// renders an animation, and per frame the program prints
//   - the sequence's update time (interpolation, instance transforms, top-level commit) and
//     render time, and their ratio (the target: under 1%);
//   - that update's parts: the interpolation alone (posesAt, timed apart), and the Embree
//     commits alone, timed inside the real frame loop by hooking rtcCommitGeometry and
//     rtcCommitScene (animation_commit_timer.h);
// then the same top level committed by raw Embree (animation_raw_top_level.h) for reference,
// and the peak resident size of a world of 100 instances against one of 1, each measured in a
// child process of its own (the target: at most 1.2 times).
// Not a test: ctest never runs it. See README.md, "animation_benchmark".
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include "benchmarks/animation_child_process.h"
#include "benchmarks/animation_commit_timer.h"
#include "benchmarks/animation_grid_scene.h"
#include "benchmarks/animation_raw_top_level.h"
#include "renderer/core/error.h"
#include "renderer/geometry/device.h"
#include "renderer/render/frame_poses.h"
#include "renderer/render/render_world.h"
#include "renderer/render/sequence_renderer.h"

namespace {

using namespace versor;
using namespace versor::bench;

struct Options {
    GridSceneOptions scene;
    bool memoryOnly = false;
    bool skipMemory = false;
    std::string keepFrames;
};

// What the benchmark measured of one frame.
struct FrameFigures {
    std::int32_t frame = 0;
    double updateSeconds = 0;
    double renderSeconds = 0;
    double interpolationSeconds = 0;
    std::optional<CommitRecord> commit;
    /// The frame's object matrices, for the raw Embree reference.
    std::vector<Mat4> matrices;
    /// Raw Embree placing the frame after the sequence: after a pause that lets TBB's workers
    /// sleep and evicts the caches, as a render does before the renderer's own update, and again
    /// back to back with the previous frame's placement (everything warm).
    RawPlacementTiming rawAfterPause, rawBackToBack;
};

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double median(std::vector<double> values) {
    if (values.empty()) return 0;
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

std::vector<Mat4> objectMatrices(const FramePoses& poses) {
    std::vector<Mat4> matrices;
    matrices.reserve(poses.objects.size());
    for (const Pose& pose : poses.objects) matrices.push_back(pose.matrix);
    return matrices;
}

// What a frame's render leaves behind for the next update, roughly: TBB's workers asleep (they
// sleep after a few milliseconds without work) and caches full of other data.
void coolDown() {
    static std::vector<unsigned char> scratch(64u << 20);
    for (std::size_t i = 0; i < scratch.size(); i += 64) scratch[i] = static_cast<unsigned char>(scratch[i] + 1);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
}

// Each object's mesh, for the raw reference to instance the same prototypes.
std::vector<std::size_t> objectMeshes(const Scene& scene) {
    std::vector<std::size_t> meshes;
    for (const SceneObject& object : scene.objects) meshes.push_back(object.mesh);
    return meshes;
}

// The child process's whole job: build the world, place it at the first frame, report the peak.
int measureMemoryOnly(const Options& options) {
    const Scene scene = makeInstanceGridScene(options.scene);
    RenderWorld world(scene);
    // As the sequence places a frame with the shutter closed: from the parts.
    const FramePoses poses = posesAt(scene, scene.animation.firstFrame);
    std::vector<TrsTransform> parts;
    for (const Pose& pose : poses.objects) parts.push_back(pose.parts);
    world.setObjectTransforms(parts);
    fmt::print("peak_rss_kib={} rss_kib={} objects={} prototypes={}\n", peakResidentKilobytes(), residentKilobytes(),
               scene.objects.size(), world.geometry().prototypeCount());
    return 0;
}

// A child process's peak and current resident size (KiB) after building the world.
struct ChildMemory {
    std::size_t peakKilobytes = 0;
    std::size_t residentKilobytes = 0;
};

std::size_t fieldAfter(const std::string& text, const std::string& key) {
    const std::size_t at = text.find(key);
    if (at == std::string::npos)
        throw Error(fmt::format("animation_benchmark: the --memory-only child printed no {}: \"{}\"", key, text));
    return std::stoull(text.substr(at + key.size()));
}

ChildMemory childMemory(const Options& options, int instances) {
    const std::string text = runSelf({"--memory-only", fmt::format("--instances={}", instances),
                                      fmt::format("--frames={}", options.scene.frames),
                                      fmt::format("--knot-segments={}", options.scene.knotSegments),
                                      fmt::format("--knot-sides={}", options.scene.knotSides)});
    return {fieldAfter(text, "peak_rss_kib="), fieldAfter(text, " rss_kib=")};
}

void printMemory(const Options& options) {
    const ChildMemory one = childMemory(options, 1);
    const ChildMemory many = childMemory(options, options.scene.instances);
    const double ratio = double(many.peakKilobytes) / double(one.peakKilobytes);
    const double extra =
        (double(many.residentKilobytes) - double(one.residentKilobytes)) / std::max(1, options.scene.instances - 1);
    fmt::print(
        "memory (a child process per line builds the world and places frame 1; peak = VmHWM, now = VmRSS):\n"
        "  {:>5} instance:  peak {:8.1f} MiB, now {:8.1f} MiB\n"
        "  {:>5} instances: peak {:8.1f} MiB, now {:8.1f} MiB\n"
        "  peak ratio {:.3f} (target <= 1.2: {}); now ratio {:.3f}, {:.1f} KiB more per added instance\n\n",
        1, one.peakKilobytes / 1024.0, one.residentKilobytes / 1024.0, options.scene.instances,
        many.peakKilobytes / 1024.0, many.residentKilobytes / 1024.0, ratio, ratio <= 1.2 ? "met" : "NOT met",
        double(many.residentKilobytes) / double(one.residentKilobytes), extra);
    std::fflush(stdout);
}

// Removes the frames' folder at the end unless the user asked to keep them.
struct FrameFolder {
    std::filesystem::path path;
    bool keep = false;
    ~FrameFolder() {
        std::error_code ignored;
        if (!keep) std::filesystem::remove_all(path, ignored);
    }
};

void printFrameHeader() {
    fmt::print("{:>6} {:>10} {:>10} {:>10} {:>10} {:>9} {:>9}\n", "frame", "update ms", "interp ms", "inst. us",
               "top us", "render s", "upd/rnd");
}

void printFrame(const FrameFigures& f) {
    fmt::print("{:>6} {:>10.3f} {:>10.3f} {:>10.1f} {:>10.1f} {:>9.3f} {:>8.3f}%\n", f.frame, 1e3 * f.updateSeconds,
               1e3 * f.interpolationSeconds, f.commit ? 1e6 * f.commit->geometrySeconds : 0.0,
               f.commit ? 1e6 * f.commit->sceneSeconds : 0.0, f.renderSeconds,
               100.0 * f.updateSeconds / f.renderSeconds);
    std::fflush(stdout);
}

// Statistics of one column over the frames, in microseconds.
std::string microseconds(const std::vector<FrameFigures>& frames, double (*get)(const FrameFigures&)) {
    std::vector<double> values;
    for (const FrameFigures& f : frames) values.push_back(1e6 * get(f));
    return fmt::format("median {:8.1f} us, min {:8.1f}, max {:8.1f}", median(values),
                       *std::min_element(values.begin(), values.end()),
                       *std::max_element(values.begin(), values.end()));
}

void printTotals(const std::vector<FrameFigures>& frames, double sequenceSeconds) {
    double update = 0, render = 0, interpolation = 0;
    for (const FrameFigures& f : frames) {
        update += f.updateSeconds;
        render += f.renderSeconds;
        interpolation += f.interpolationSeconds;
    }
    const double ratio = update / render;
    fmt::print("\ntotal over {} frames: update {:.4f} s, render {:.2f} s, update/render {:.4f}% (target < 1%: {})\n",
               frames.size(), update, render, 100.0 * ratio, ratio < 0.01 ? "met" : "NOT met");
    fmt::print("  of the update: interpolation (posesAt, timed apart) {:.4f} s\n", interpolation);
    fmt::print(
        "  renderSequence wall time {:.2f} s; besides update and render (the BVH build once, EXR "
        "writing): {:.2f} s\n",
        sequenceSeconds, sequenceSeconds - update - render);
    fmt::print("per-frame Embree commits (from frame 2; frame 1 shares its clock with the world's build):\n");
    const std::vector<FrameFigures> later(frames.begin() + (frames.size() > 1 ? 1 : 0), frames.end());
    fmt::print("  versor top level     rtcCommitScene:    {}\n",
               microseconds(later, [](const FrameFigures& f) { return f.commit ? f.commit->sceneSeconds : 0.0; }));
    fmt::print("  raw, after a pause   rtcCommitScene:    {}\n",
               microseconds(later, [](const FrameFigures& f) { return f.rawAfterPause.commitSeconds; }));
    fmt::print("  raw, back to back    rtcCommitScene:    {}\n",
               microseconds(later, [](const FrameFigures& f) { return f.rawBackToBack.commitSeconds; }));
    fmt::print("  versor instances     rtcCommitGeometry: {}\n",
               microseconds(later, [](const FrameFigures& f) { return f.commit ? f.commit->geometrySeconds : 0.0; }));
    fmt::print("  raw, after a pause   set+commit geoms:  {}\n",
               microseconds(later, [](const FrameFigures& f) { return f.rawAfterPause.instanceSeconds; }));
    fmt::print("  versor whole update:                    {}\n",
               microseconds(later, [](const FrameFigures& f) { return f.updateSeconds; }));
}

std::filesystem::path framesFolder(const Options& options) {
    if (!options.keepFrames.empty()) return options.keepFrames;
    return std::filesystem::temp_directory_path() / fmt::format("versor-animation-benchmark-{}", getpid());
}

int run(const Options& options) {
    requireCommitFunctions();
    if (options.memoryOnly) return measureMemoryOnly(options);
    if (std::string(VERSOR_BUILD_TYPE) != "Release")
        fmt::print(stderr, "animation_benchmark: warning: built as \"{}\", not Release: timings mean little\n",
                   VERSOR_BUILD_TYPE);
    if (!options.skipMemory) printMemory(options);

    FrameFolder folder{framesFolder(options), !options.keepFrames.empty()};
    std::filesystem::create_directories(folder.path);
    GridSceneOptions sceneOptions = options.scene;
    sceneOptions.outputFolder = folder.path.string();
    const Scene scene = makeInstanceGridScene(sceneOptions);
    fmt::print(
        "{} instances of one {}-triangle mesh ({} triangles), frames {}-{}, {}x{}, {} spp, max depth {}, "
        "{} threads, {}\nframes written to {}\n\n",
        options.scene.instances, scene.meshes.back().mesh.triangles.size(), instancedTriangleCount(scene),
        scene.animation.firstFrame, scene.animation.lastFrame, scene.output.width, scene.output.height,
        scene.output.samplesPerPixel, scene.render.maxDepth, scene.render.threads, Device().description(),
        folder.path.string());

    // The interpolation alone, before the sequence: what posesAt costs at each frame.
    std::vector<FrameFigures> frames;
    for (std::int32_t f = scene.animation.firstFrame; f <= scene.animation.lastFrame; ++f) {
        FrameFigures figures;
        figures.frame = f;
        const auto start = std::chrono::steady_clock::now();
        const FramePoses poses = posesAt(scene, f);
        figures.interpolationSeconds = secondsSince(start);
        figures.matrices = objectMatrices(poses);
        frames.push_back(std::move(figures));
    }
    RawTopLevel raw(scene.meshes, objectMeshes(scene));  // built before: its BVH build is not timed

    printFrameHeader();
    SequenceCallbacks callbacks;
    callbacks.frameStarted = [](std::int32_t, std::size_t, std::size_t) { clearCommitLog(); };
    callbacks.frameFinished = [&](const FrameOutcome& outcome, std::size_t index, std::size_t) {
        FrameFigures& f = frames.at(index);
        f.updateSeconds = outcome.updateSeconds;
        f.renderSeconds = outcome.statistics.renderSeconds;
        // No commit happens during the render, so the frame's last scene commit is the one that
        // placed it (frame 1 also logs the world's builds before it).
        const std::vector<CommitRecord> log = commitLog();
        if (!log.empty()) f.commit = log.back();
        printFrame(f);
    };
    const auto sequenceStart = std::chrono::steady_clock::now();
    const SequenceResult result = renderSequence(scene, SequenceOptions{}, callbacks);
    const double sequenceSeconds = secondsSince(sequenceStart);
    if (result.frames.size() != frames.size())
        throw Error(fmt::format("animation_benchmark: renderSequence finished {} of {} frames", result.frames.size(),
                                frames.size()));

    // The raw reference runs after the sequence, which it would otherwise disturb: placing a
    // frame warms TBB's workers and the caches for whatever commits next.
    for (FrameFigures& f : frames) {
        coolDown();
        f.rawAfterPause = raw.place(f.matrices);
    }
    for (FrameFigures& f : frames) f.rawBackToBack = raw.place(f.matrices);
    printTotals(frames, sequenceSeconds);
    fmt::print("  mesh BVH builds over the sequence: {}\n", result.meshBuilds);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    Options options;
    CLI::App app("Versor animation benchmark: per-frame update against render time, and instancing memory");
    app.add_option("--frames", options.scene.frames, "Frames 1..N")->check(CLI::Range(2, 100000));
    app.add_option("--instances", options.scene.instances, "Instances of the mesh")->check(CLI::Range(1, 1000000));
    app.add_option("--spp", options.scene.samplesPerPixel, "Samples per pixel")->check(CLI::Range(1, 1 << 20));
    app.add_option("--res", options.scene.resolution, "Image width and height")->check(CLI::Range(1, 65536));
    app.add_option("--threads", options.scene.threads, "Render threads (0: all)")->check(CLI::Range(0, 4096));
    app.add_option("--knot-segments", options.scene.knotSegments, "Rings along the knot")
        ->check(CLI::Range(3, 1 << 20));
    app.add_option("--knot-sides", options.scene.knotSides, "Vertices around each ring")->check(CLI::Range(3, 1 << 16));
    app.add_flag("--skip-memory", options.skipMemory, "Do not measure memory in child processes");
    app.add_flag("--memory-only", options.memoryOnly, "Build the world, print its peak RSS and exit (the child's job)");
    app.add_option("--keep-frames", options.keepFrames, "Write the frames to this folder and keep them");
    CLI11_PARSE(app, argc, argv);
    try {
        return run(options);
    } catch (const std::exception& e) {
        fmt::print(stderr, "animation_benchmark: error: {}\n", e.what());
        return 1;
    }
}
