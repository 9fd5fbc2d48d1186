#include "renderer/render/render_key.h"

#include <filesystem>
#include <system_error>

#include <fmt/format.h>

#include "renderer/core/fingerprint.h"
#include "renderer/core/version.h"

namespace versor {

namespace {

// A missing or unreadable input changes the key too (it renders differently, or fails).
std::string fileStamp(const std::string& path) {
    std::error_code error;
    const auto size = std::filesystem::file_size(path, error);
    if (error) return fmt::format("{}:missing", path);
    const auto time = std::filesystem::last_write_time(path, error);
    if (error) return fmt::format("{}:{}:unknown-time", path, size);
    return fmt::format("{}:{}:{}", path, size, time.time_since_epoch().count());
}

}  // namespace

std::string renderKey(const Scene& scene, std::int32_t frame) {
    const OutputSettings& out = scene.output;
    const RenderSettings& render = scene.render;
    std::string text = fmt::format(
        "versor {}|scene {}|{}x{} spp {}|seed {} frozen {}|depth {} rr {}|aovs {}{}{}{}|type {} compression {} preview "
        "{}|"
        "shutter {} {}|frame {}",
        kVersion, scene.sourceHash, out.width, out.height, out.samplesPerPixel, render.seed, render.frozenNoise,
        render.maxDepth, render.russianRouletteStartDepth, out.aovs.albedo, out.aovs.normal, out.aovs.depth,
        out.aovs.variance, static_cast<int>(out.pixelType), static_cast<int>(out.compression),
        // The view and exposure make the preview, not the EXR: they count only with a preview.
        out.preview ? fmt::format("true view {} exposure {}", displayViewName(out.display.view), out.display.exposure)
                    : "false",
        scene.animation.shutter.open, scene.animation.shutter.close, frame);
    // Only when on, so that the frames rendered before adaptive sampling existed keep their keys.
    const AdaptiveSettings& adaptive = out.adaptive;
    if (adaptive.enabled())
        text += fmt::format("|noise threshold {} min spp {}", adaptive.noiseThreshold,
                            adaptive.minSamples(out.samplesPerPixel));
    if (out.aovs.sampleCount) text += "|aov spp";
    if (out.aovs.motion) text += "|aov motion";
    if (out.denoise == DenoiseMode::EachFrame) text += "|denoise";
    if (out.denoise == DenoiseMode::Temporal) text += "|denoise temporal";
    // A time-limited frame is complete whatever the limit let it reach: its key is the limit's.
    if (render.timeLimitSeconds > 0) text += fmt::format("|time limit {}", render.timeLimitSeconds);
    for (const std::string& input : scene.inputFiles) {
        text += '|';
        text += fileStamp(input);
    }
    return fingerprint(text);
}

}  // namespace versor
