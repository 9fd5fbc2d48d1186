#include "tools/override_options.h"

#include <fmt/format.h>

#include "renderer/core/usage_error.h"
#include "renderer/denoise/temporal_filter.h"
#include "renderer/scene/nearest_name.h"
#include "tools/number_range.h"

namespace versor::tools {

CLI::Validator frameFileValidator(FrameFormats allowed) {
    return CLI::Validator(
        [allowed](std::string& path) {
            const std::optional<std::string> problem = frameExtensionProblem(path, allowed);
            return problem ? fmt::format("\"{}\": {}", path, *problem) : std::string();
        },
        allowed == FrameFormats::ExrOnly ? "PATH.exr" : "PATH.exr|png|jpg|tif");
}

CLI::Validator displayViewValidator() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            if (parseDisplayView(text)) return {};
            return fmt::format("no view \"{}\"; {}", text, nameHint(text, kDisplayViewNames));
        },
        "standard|filmic");
}

CLI::Validator noiseThresholdValidator() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            try {
                parseNoiseThreshold(text);
            } catch (const Error& e) {
                return std::string(e.what()).substr(std::string_view("--noise-threshold: ").size());
            }
            return {};
        },
        fmt::format("in (0, {:g}]", kMaxNoiseThreshold));
}

CLI::Validator timeLimitValidator() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            try {
                parseTimeLimit(text);
            } catch (const Error& e) {
                return std::string(e.what()).substr(std::string_view("--time-limit: ").size());
            }
            return {};
        },
        fmt::format("in (0, {}]", kMaxTimeLimitSeconds));
}

void OverrideOptions::attach(CLI::App& command, const std::string& threadsHelp, const std::string& outputHelp) {
    command.add_option("--spp", samplesPerPixel, "Samples per pixel; with --noise-threshold, the most a pixel takes")
        ->check(numberRange(1, kMaxSamplesPerPixel));
    command
        .add_option("--noise-threshold", noiseThreshold,
                    "Adaptive sampling: each pixel stops once its estimated relative standard error is below E "
                    "(e.g. 0.02), after at least --min-spp samples; the image is still the same at any thread count")
        ->type_name("E")
        ->check(noiseThresholdValidator());
    command
        .add_option("--min-spp", minSamplesPerPixel,
                    fmt::format("The fewest samples a pixel takes with adaptive sampling (default {}, or --spp if "
                                "fewer)",
                                kDefaultMinSamplesPerPixel))
        ->check(numberRange(1, kMaxSamplesPerPixel));
    command
        .add_option("--time-limit", timeLimit,
                    "Seconds a frame may take: it stops after the last round of samples (the powers of two up to "
                    "--spp) that fits, and its header records the spp reached, which renders the same image again")
        ->type_name("SECONDS")
        ->check(timeLimitValidator());
    command.add_option("--resolution", resolution, "Image size as WIDTHxHEIGHT, e.g. 1280x720");
    command.add_option("--threads", threads, threadsHelp)->check(numberRange(0, kMaxThreadsOverride));
    command.add_option("--seed", seed, "Seed of every random number");
    command.add_option("--max-depth", maxDepth, "Bounces after the first hit (0 = direct light only)")
        ->check(numberRange(0, kMaxDepthOverride));
    command.add_option("-o,--output", output, outputHelp)->check(frameFileValidator());
    command
        .add_option("--view", view,
                    "Display view of .png/.jpg/.tif frames and preview PNGs: filmic (default; rolls highlights "
                    "off, the ACES 1.0 SDR-video transform) or standard (clipped sRGB); EXR frames stay "
                    "scene-linear")
        ->check(displayViewValidator());
    command
        .add_option("--exposure", exposure,
                    "Exposure in stops for the same pictures: values are multiplied by 2^EV before the view")
        ->check(numberRange(-kMaxExposureStops, kMaxExposureStops));
    command.add_flag("--denoise", denoise,
                     fmt::format("Denoise every frame (NFOR, on the CPU): R, G, B are the denoised colour, and the "
                                 "rendered colour stays as noisy.R/G/B with the halves, variance and features "
                                 "`versor denoise` reads again; needs --spp {} or more",
                                 kMinDenoiseSamplesPerPixel));
    command
        .add_flag(
            "--denoise-temporal", denoiseTemporal,
            fmt::format("Denoise as --denoise does, then, once every frame of the sequence is written, "
                        "each frame again averaged with up to {} frames either side where they agree within "
                        "the noise left (following the motion AOV, which it adds, and at and around the same pixel)",
                        kTemporalRadius))
        ->excludes("--denoise");
}

SceneOverrides OverrideOptions::sceneOverrides() const {
    SceneOverrides overrides;
    overrides.samplesPerPixel = samplesPerPixel;
    overrides.minSamplesPerPixel = minSamplesPerPixel;
    try {
        if (noiseThreshold) overrides.noiseThreshold = parseNoiseThreshold(*noiseThreshold);
        if (timeLimit) overrides.timeLimitSeconds = parseTimeLimit(*timeLimit);
        if (resolution) overrides.resolution = parseResolution(*resolution);
        overrides.checkSampleCounts();
    } catch (const Error& e) {
        throw UsageError(e.what());
    }
    overrides.threads = threads;
    overrides.seed = seed;
    overrides.maxDepth = maxDepth;
    overrides.output = output;
    if (view) overrides.view = parseDisplayView(*view);
    overrides.exposure = exposure;
    if (denoise) overrides.denoise = DenoiseMode::EachFrame;
    if (denoiseTemporal) overrides.denoise = DenoiseMode::Temporal;
    return overrides;
}

std::vector<std::pair<std::string, std::string>> OverrideOptions::arguments() const {
    std::vector<std::pair<std::string, std::string>> result;
    const auto add = [&](const char* option, const auto& value) {
        if (value) result.emplace_back(option, fmt::format("{}", *value));
    };
    add("--spp", samplesPerPixel);
    add("--noise-threshold", noiseThreshold);
    add("--min-spp", minSamplesPerPixel);
    add("--time-limit", timeLimit);
    add("--resolution", resolution);
    add("--threads", threads);
    add("--seed", seed);
    add("--max-depth", maxDepth);
    add("-o", output);
    add("--view", view);
    add("--exposure", exposure);
    if (denoise) result.emplace_back("--denoise", "on");
    if (denoiseTemporal) result.emplace_back("--denoise-temporal", "on");
    return result;
}

}  // namespace versor::tools
