#include "tools/render_command.h"

#include <cstdio>
#include <regex>

#include <fmt/core.h>

#include "renderer/core/error.h"
#include "renderer/render/scene_renderer.h"
#include "renderer/render/tile_scheduler.h"
#include "renderer/scene/scene_loader.h"
#include "tools/interrupt.h"
#include "tools/progress_display.h"

namespace versor::tools {

namespace {

// "WxH" as two positive integers.
std::pair<int, int> parseResolution(const std::string& text) {
    static const std::regex pattern(R"(([1-9][0-9]{0,4})[xX]([1-9][0-9]{0,4}))");
    std::smatch match;
    if (!std::regex_match(text, match, pattern) || std::stoi(match[1]) > kMaxImageSide || std::stoi(match[2]) > kMaxImageSide)
        throw Error(fmt::format("--resolution: expected WIDTHxHEIGHT such as 640x480, each side 1 to {}, found \"{}\"",
                                kMaxImageSide, text));
    return {std::stoi(match[1]), std::stoi(match[2])};
}

void applyOverrides(const RenderCommand& command, Scene& scene) {
    if (command.samplesPerPixel) scene.output.samplesPerPixel = *command.samplesPerPixel;
    if (command.resolution) std::tie(scene.output.width, scene.output.height) = parseResolution(*command.resolution);
    if (command.threads) scene.render.threads = *command.threads;
    if (command.seed) scene.render.seed = *command.seed;
    if (command.maxDepth) scene.render.maxDepth = *command.maxDepth;
    if (command.output) scene.output.path = *command.output;
}

std::string millions(double perSecond) { return fmt::format("{:.2f} M", perSecond / 1e6); }

}  // namespace

CLI::App* RenderCommand::attach(CLI::App& app) {
    CLI::App* sub = app.add_subcommand("render", "Render a scene file to OpenEXR");
    sub->add_option("scene", scenePath, "The scene file (JSON; see scenes/README.md)")->required();
    sub->add_option("--spp", samplesPerPixel, "Samples per pixel")->check(CLI::Range(1, 1 << 24));
    sub->add_option("--resolution", resolution, "Image size as WIDTHxHEIGHT, e.g. 1280x720");
    sub->add_option("--threads", threads, "Worker threads (0 = all); the image does not depend on it")
        ->check(CLI::Range(0, 4096));
    sub->add_option("--seed", seed, "Seed of every random number");
    sub->add_option("--max-depth", maxDepth, "Bounces after the first hit (0 = direct light only)")
        ->check(CLI::Range(0, 1024));
    sub->add_option("-o,--output", output, "Output EXR path (relative to the current folder)");
    sub->add_flag("-q,--quiet", quiet, "Nothing on stderr but warnings and errors");
    return sub;
}

int RenderCommand::run() const {
    Scene scene = loadScene(scenePath);
    applyOverrides(*this, scene);
    const int threads = resolveThreadCount(scene.render.threads);
    if (!quiet)
        fmt::print(stderr, "versor: rendering {} at {}x{}, {} spp, max depth {}, {} threads\n", scenePath,
                   scene.output.width, scene.output.height, scene.output.samplesPerPixel, scene.render.maxDepth, threads);

    ProgressDisplay progress("render", !quiet);
    SceneRenderCallbacks callbacks;
    callbacks.cancel = &installInterruptHandler();
    callbacks.progress = [&](int done, int total) { progress.update(done, total); };
    const std::optional<WrittenFrame> written = renderStill(scene, callbacks);
    progress.finish();
    if (!written) {
        fmt::print(stderr, "versor: interrupted; no frame was written\n");
        return 130;
    }
    if (!quiet) {
        const FrameStatistics& s = written->statistics;
        const double seconds = s.renderSeconds > 0 ? s.renderSeconds : 1e-9;
        fmt::print(stderr, "versor: rendered in {:.2f} s: {}samples/s, {}rays/s ({}closest + {}shadow)\n", s.renderSeconds,
                   millions(double(s.samples) / seconds), millions(double(s.rays.closest + s.rays.shadow) / seconds),
                   millions(double(s.rays.closest) / seconds), millions(double(s.rays.shadow) / seconds));
    }
    if (!quiet)
        fmt::print(stderr, "versor: wrote {}{}\n", written->exrPath,
                   written->previewPath.empty() ? "" : " and " + written->previewPath);
    return 0;
}

}  // namespace versor::tools
