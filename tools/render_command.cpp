#include "tools/render_command.h"

#include <chrono>
#include <cstdio>

#include <fmt/core.h>

#include "renderer/core/duration_text.h"
#include "renderer/core/error.h"
#include "renderer/core/plural.h"
#include "renderer/core/seconds_since.h"
#include "renderer/core/usage_error.h"
#include "renderer/render/sequence_renderer.h"
#include "renderer/render/tile_scheduler.h"
#include "renderer/scene/scene_loader.h"
#include "renderer/scene/scene_overrides.h"
#include "renderer/sequence/frame_list.h"
#include "renderer/sequence/output_pattern.h"
#include "tools/interrupt.h"
#include "tools/progress_display.h"

namespace versor::tools {

namespace {

// Millions, spelled as batch and the benchmarks spell them: "1.45 M samples/s".
std::string millions(double perSecond) { return fmt::format("{:.2f} M", perSecond / 1e6); }

// Totals over the frames rendered (not skipped), for the closing lines.
struct Totals {
    std::size_t rendered = 0, skipped = 0;
    double renderSeconds = 0;
    std::uint64_t samples = 0, rays = 0, closest = 0, shadow = 0;

    void add(const FrameOutcome& frame) {
        if (frame.skipped) {
            ++skipped;
            return;
        }
        ++rendered;
        renderSeconds += frame.statistics.renderSeconds;
        samples += frame.statistics.samples;
        closest += frame.statistics.rays.closest;
        shadow += frame.statistics.rays.shadow;
        rays += frame.statistics.rays.closest + frame.statistics.rays.shadow;
    }

    std::string rates() const {
        const double s = renderSeconds > 0 ? renderSeconds : 1e-9;
        return fmt::format("{} samples/s, {} rays/s ({} closest + {} shadow)", millions(double(samples) / s),
                           millions(double(rays) / s), millions(double(closest) / s), millions(double(shadow) / s));
    }
};

}  // namespace

CLI::App* RenderCommand::attach(CLI::App& app) {
    CLI::App* sub =
        app.add_subcommand("render", "Render a scene file's frames to OpenEXR, or to PNG/JPEG/TIFF pictures");
    sub->footer(
        "Exit codes: 0 done, 1 error, 2 bad command line (also a value found bad only once the scene is read), 130 "
        "interrupted.");
    sub->add_option("scene", scenePath, "The scene file: JSON (see scenes/README.md), or a glTF 2.0 .gltf or .glb")
        ->required();
    selection.attach(*sub, "render");
    gltf.attach(*sub);
    sub->add_flag("--resume", resume, "Skip frames whose file is complete and was rendered with these same settings");
    overrides.attach(*sub, "Worker threads (0 = all); the image does not depend on it",
                     "Output path (relative to the current folder): .exr for the scene-linear OpenEXR, or .png, .jpg, "
                     ".tif for a picture through --view at --exposure; for an animation a pattern "
                     "such as renders/shot.####.exr, one digit per #. Never replaces anything but a regular file "
                     "that is not one of the render's inputs");
    sub->add_flag("-q,--quiet", quiet, "Nothing on stderr but warnings and errors");
    return sub;
}

int RenderCommand::run() const {
    const auto start = std::chrono::steady_clock::now();
    Scene scene = loadScene(scenePath, gltf.choicesFor(scenePath));
    overrides.sceneOverrides().applyTo(scene);
    // (A batch's --min-spp is a default for every job, adaptive or not; here it is for this scene.)
    if (overrides.minSamplesPerPixel && !scene.output.adaptive.enabled())
        throw UsageError(
            fmt::format("--min-spp: {} has no \"noise_threshold\" and none was given; --min-spp is the "
                        "fewest samples of adaptive sampling, give --noise-threshold too",
                        scenePath));
    SequenceOptions options;
    options.frames = selection.resolve(scene);
    options.resume = resume;
    options.outputOrigin = overrides.output ? "--output" : scenePath + ": /output/path";
    options.outputBasis = overrides.output ? "relative to the current folder" : sceneOutputBasis(scenePath);
    return renderSceneFrames(scene, scenePath, options, quiet, start);
}

int renderSceneFrames(const Scene& scene, const std::string& scenePath, const SequenceOptions& options, bool quiet,
                      std::chrono::steady_clock::time_point start) {
    const std::vector<std::int32_t> frames = selectedFrames(scene, options);
    const bool animated = scene.animation.animated;
    const int threads = resolveThreadCount(scene.render.threads);
    if (!quiet)
        fmt::print(stderr, "versor: rendering {}{} at {}x{}, {} spp, max depth {}, {} threads\n", scenePath,
                   animated ? fmt::format(", {} ({})", plural(frames.size(), "frame"), formatFrameList(frames, 6)) : "",
                   scene.output.width, scene.output.height, scene.output.samplesPerPixel, scene.render.maxDepth,
                   threads);

    std::optional<ProgressDisplay> progress;
    Totals totals;
    SequenceCallbacks callbacks;
    callbacks.cancel = &installInterruptHandler();
    callbacks.frameStarted = [&](std::int32_t frame, std::size_t index, std::size_t count) {
        progress.emplace(animated ? fmt::format("frame {} ({}/{})", frame, index + 1, count) : "render", !quiet);
    };
    callbacks.tileProgress = [&](int done, int total) { progress->update(done, total); };
    FramesRemaining remaining(frames.size(), start);
    callbacks.frameFinished = [&](const FrameOutcome& frame, std::size_t index, std::size_t count) {
        progress->finish();
        totals.add(frame);
        remaining.finished(!frame.skipped);
        if (quiet || !animated) return;
        const std::string eta = remaining.text();
        if (frame.skipped) {
            fmt::print(stderr, "versor: frame {} ({}/{}): already complete, skipped{}\n", frame.frame, index + 1, count,
                       eta);
        } else {
            const double s = frame.statistics.renderSeconds > 0 ? frame.statistics.renderSeconds : 1e-9;
            fmt::print(stderr, "versor: frame {} ({}/{}): {:.2f} s, {} samples/s -> {}{}\n", frame.frame, index + 1,
                       count, frame.statistics.renderSeconds, millions(double(frame.statistics.samples) / s),
                       frame.exrPath, eta);
        }
    };
    callbacks.frameDenoisedAgain = [&](const std::string& path, std::size_t index, std::size_t count, double seconds) {
        if (!quiet)
            fmt::print(stderr, "versor: denoised again with its neighbouring frames ({}/{}): {:.2f} s -> {}\n",
                       index + 1, count, seconds, path);
    };
    const SequenceResult result = renderSequence(scene, options, callbacks);
    if (progress) progress->finish();

    if (result.cancelled) {
        if (result.frames.empty()) {
            fmt::print(stderr, "versor: interrupted; no frame was written\n");
        } else {
            std::vector<std::int32_t> done;
            for (const FrameOutcome& frame : result.frames) done.push_back(frame.frame);
            fmt::print(stderr, "versor: interrupted; kept the {} ({}), no partial frame is left\n",
                       plural(done.size(), "finished frame"), formatFrameList(done, 6));
        }
        return 130;
    }
    if (quiet) return 0;
    if (!animated) {
        const FrameOutcome& frame = result.frames.front();
        fmt::print(stderr, "versor: rendered in {:.2f} s: {}\n", frame.statistics.renderSeconds, totals.rates());
        fmt::print(stderr, "versor: wrote {}{}\n", frame.exrPath,
                   frame.previewPath.empty() ? "" : " and " + frame.previewPath);
        return 0;
    }
    if (totals.rendered > 0)
        fmt::print(stderr, "versor: rendered {} in {} ({:.2f} s per frame): {}\n", plural(totals.rendered, "frame"),
                   formatSeconds(secondsSince(start)), totals.renderSeconds / double(totals.rendered), totals.rates());
    if (totals.skipped > 0)
        fmt::print(stderr, "versor: skipped {} already complete (--resume)\n", plural(totals.skipped, "frame"));
    fmt::print(stderr, "versor: {} {} {} in {}\n", frames.size() == 1 ? "frame" : "frames", formatFrameList(frames, 6),
               frames.size() == 1 ? "is" : "are",
               frames.size() == 1 ? result.frames.front().exrPath
                                  : withDefaultFramePlaceholder(scene.output.path, 4, options.outputOrigin));
    return 0;
}

}  // namespace versor::tools
