#include "tools/override_options.h"

#include <fmt/format.h>

#include "renderer/core/usage_error.h"
#include "renderer/sequence/frame_file_format.h"
#include "tools/number_range.h"

namespace versor::tools {

CLI::Validator frameFileValidator() {
    return CLI::Validator(
        [](std::string& path) {
            const std::optional<std::string> problem = frameExtensionProblem(path);
            return problem ? fmt::format("\"{}\": {}", path, *problem) : std::string();
        },
        "PATH.exr");
}

void OverrideOptions::attach(CLI::App& command, const std::string& threadsHelp, const std::string& outputHelp) {
    command.add_option("--spp", samplesPerPixel, "Samples per pixel")->check(numberRange(1, kMaxSamplesPerPixel));
    command.add_option("--resolution", resolution, "Image size as WIDTHxHEIGHT, e.g. 1280x720");
    command.add_option("--threads", threads, threadsHelp)->check(numberRange(0, kMaxThreadsOverride));
    command.add_option("--seed", seed, "Seed of every random number");
    command.add_option("--max-depth", maxDepth, "Bounces after the first hit (0 = direct light only)")
        ->check(numberRange(0, kMaxDepthOverride));
    command.add_option("-o,--output", output, outputHelp)->check(frameFileValidator());
}

SceneOverrides OverrideOptions::sceneOverrides() const {
    SceneOverrides overrides;
    overrides.samplesPerPixel = samplesPerPixel;
    try {
        if (resolution) overrides.resolution = parseResolution(*resolution);
    } catch (const Error& e) {
        throw UsageError(e.what());
    }
    overrides.threads = threads;
    overrides.seed = seed;
    overrides.maxDepth = maxDepth;
    overrides.output = output;
    return overrides;
}

std::vector<std::pair<std::string, std::string>> OverrideOptions::arguments() const {
    std::vector<std::pair<std::string, std::string>> result;
    const auto add = [&](const char* option, const auto& value) {
        if (value) result.emplace_back(option, fmt::format("{}", *value));
    };
    add("--spp", samplesPerPixel);
    add("--resolution", resolution);
    add("--threads", threads);
    add("--seed", seed);
    add("--max-depth", maxDepth);
    add("-o", output);
    return result;
}

}  // namespace versor::tools
