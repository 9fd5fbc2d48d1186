#include "renderer/scene/scene_overrides.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <tuple>

#include <fmt/format.h>

#include "renderer/core/error.h"
#include "renderer/scene/nearest_name.h"
#include "renderer/sequence/frame_file_format.h"
#include "renderer/sequence/frame_list.h"

namespace versor {

namespace {

// A whole decimal number in [low, high], or nothing: no sign for unsigned types, no spaces,
// no trailing characters.
template <typename T>
std::optional<T> parseInteger(std::string_view text, T low, T high) {
    T value{};
    const char* end = text.data() + text.size();
    const auto [ptr, error] = std::from_chars(text.data(), end, value);
    if (text.empty() || error != std::errc() || ptr != end || value < low || value > high) return std::nullopt;
    return value;
}

template <typename T>
T requireInteger(std::string_view where, std::string_view option, std::string_view text, T low, T high) {
    if (const std::optional<T> value = parseInteger<T>(text, low, high)) return *value;
    throw Error(fmt::format("{}{}: expected an integer from {} to {}, found \"{}\"", where, option, low, high, text));
}

// Quotes a value for toString() only when it would not read back as one word.
std::string quoted(const std::string& value) {
    if (!value.empty() && value.find_first_of(" \t\"'#\\") == std::string::npos) return value;
    std::string text = "\"";
    for (const char c : value) {
        if (c == '"' || c == '\\') text += '\\';
        text += c;
    }
    return text + '"';
}

}  // namespace

Resolution parseResolution(std::string_view text, std::string_view origin) {
    const std::size_t x = text.find_first_of("xX");
    const auto side = [&](std::string_view digits) -> std::optional<int> {
        // Up to five digits without a leading zero, as "640", never "0640" or "+640".
        if (digits.empty() || digits.size() > 5 || digits.front() == '0') return std::nullopt;
        return parseInteger<int>(digits, 1, kMaxImageSide);
    };
    std::optional<int> width, height;
    if (x != std::string_view::npos) {
        width = side(text.substr(0, x));
        height = side(text.substr(x + 1));
    }
    if (!width || !height)
        throw Error(fmt::format("{}: expected WIDTHxHEIGHT such as 640x480, each side 1 to {}, found \"{}\"", origin,
                                kMaxImageSide, text));
    return {*width, *height};
}

DisplayView parseDisplayViewOption(std::string_view text, std::string_view origin) {
    if (const std::optional<DisplayView> view = parseDisplayView(text)) return *view;
    throw Error(fmt::format("{}: no view \"{}\"; {}", origin, text, nameHint(text, kDisplayViewNames)));
}

namespace {
// The whole of `text` as a double (std::from_chars: no sign prefix '+', no spaces), or nullopt.
std::optional<double> wholeDouble(std::string_view text) {
    double value = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, error] = std::from_chars(text.data(), end, value);
    if (text.empty() || error != std::errc() || ptr != end) return std::nullopt;
    return value;
}
}  // namespace

double parseExposure(std::string_view text, std::string_view origin) {
    const std::optional<double> parsed = wholeDouble(text);
    const double value = parsed.value_or(0);
    if (!parsed || !std::isfinite(value) || std::abs(value) > kMaxExposureStops)
        throw Error(fmt::format("{}: expected a number of stops from {} to {}, found \"{}\"", origin,
                                -kMaxExposureStops, kMaxExposureStops, text));
    return value;
}

double parseNoiseThreshold(std::string_view text, std::string_view origin) {
    const std::optional<double> parsed = wholeDouble(text);
    const double value = parsed.value_or(0);
    if (!parsed || !(value > 0 && value <= kMaxNoiseThreshold))
        throw Error(
            fmt::format("{}: expected a relative standard error above 0 and at most {:g}, such as 0.02, "
                        "found \"{}\"",
                        origin, kMaxNoiseThreshold, text));
    return value;
}

double parseTimeLimit(std::string_view text, std::string_view origin) {
    const std::optional<double> parsed = wholeDouble(text);
    const double value = parsed.value_or(0);
    if (!parsed || !(value > 0 && value <= kMaxTimeLimitSeconds))
        throw Error(fmt::format("{}: expected seconds above 0 and at most {}, such as 600, found \"{}\"", origin,
                                kMaxTimeLimitSeconds, text));
    return value;
}

double parseFramesPerSecond(std::string_view text, std::string_view origin) {
    const std::optional<double> parsed = wholeDouble(text);
    const double value = parsed.value_or(0);
    if (!parsed || !(value >= kMinFramesPerSecond && value <= kMaxFramesPerSecond))
        throw Error(fmt::format("{}: expected frames per second from {:g} to {:g}, such as 24, found \"{}\"", origin,
                                kMinFramesPerSecond, kMaxFramesPerSecond, text));
    return value;
}

void SceneOverrides::applyTo(Scene& scene) const {
    if (samplesPerPixel) scene.output.samplesPerPixel = *samplesPerPixel;
    if (noiseThreshold) scene.output.adaptive.noiseThreshold = *noiseThreshold;
    if (minSamplesPerPixel) scene.output.adaptive.minSamplesPerPixel = *minSamplesPerPixel;
    if (timeLimitSeconds) scene.render.timeLimitSeconds = *timeLimitSeconds;
    if (resolution) std::tie(scene.output.width, scene.output.height) = std::tie(resolution->width, resolution->height);
    if (threads) scene.render.threads = *threads;
    if (seed) scene.render.seed = *seed;
    if (maxDepth) scene.render.maxDepth = *maxDepth;
    if (output) scene.output.path = *output;
    if (view) scene.output.display.view = *view;
    if (exposure) scene.output.display.exposure = *exposure;
    if (denoise) scene.output.denoise = *denoise;
}

SceneOverrides SceneOverrides::over(const SceneOverrides& defaults) const {
    SceneOverrides merged = *this;
    if (!merged.samplesPerPixel) merged.samplesPerPixel = defaults.samplesPerPixel;
    if (!merged.noiseThreshold) merged.noiseThreshold = defaults.noiseThreshold;
    if (!merged.minSamplesPerPixel) merged.minSamplesPerPixel = defaults.minSamplesPerPixel;
    if (!merged.timeLimitSeconds) merged.timeLimitSeconds = defaults.timeLimitSeconds;
    if (!merged.resolution) merged.resolution = defaults.resolution;
    if (!merged.threads) merged.threads = defaults.threads;
    if (!merged.seed) merged.seed = defaults.seed;
    if (!merged.maxDepth) merged.maxDepth = defaults.maxDepth;
    if (!merged.output) merged.output = defaults.output;
    if (!merged.view) merged.view = defaults.view;
    if (!merged.exposure) merged.exposure = defaults.exposure;
    if (!merged.denoise) merged.denoise = defaults.denoise;
    if (!merged.frames) merged.frames = defaults.frames;
    if (!merged.gltfScene) merged.gltfScene = defaults.gltfScene;
    if (!merged.camera) merged.camera = defaults.camera;
    if (!merged.animation) merged.animation = defaults.animation;
    if (!merged.framesPerSecond) merged.framesPerSecond = defaults.framesPerSecond;
    return merged;
}

GltfChoices SceneOverrides::gltfChoicesFor(const std::string& scenePath, std::string_view where) const {
    const std::pair<const char*, bool> given[] = {{"--gltf-scene", gltfScene.has_value()},
                                                  {"--camera", camera.has_value()},
                                                  {"--animation", animation.has_value()},
                                                  {"--fps", framesPerSecond.has_value()}};
    if (!isGltfPath(scenePath))
        for (const auto& [option, set] : given)
            if (set)
                throw Error(fmt::format("{}{} applies to glTF files (.gltf, .glb), and {} is a scene file", where,
                                        option, scenePath));
    GltfChoices choices;
    choices.scene = gltfScene;
    choices.camera = camera;
    choices.animation = animation;
    if (framesPerSecond) choices.framesPerSecond = *framesPerSecond;
    return choices;
}

bool SceneOverrides::empty() const { return *this == SceneOverrides{}; }

void SceneOverrides::checkSampleCounts(std::string_view where) const {
    if (minSamplesPerPixel && samplesPerPixel && *minSamplesPerPixel > *samplesPerPixel)
        throw Error(fmt::format("{}--min-spp: expected at most --spp ({}), the most samples a pixel takes, found {}",
                                where, *samplesPerPixel, *minSamplesPerPixel));
}

std::vector<std::pair<std::string, std::string>> SceneOverrides::options() const {
    std::vector<std::pair<std::string, std::string>> pairs;
    const auto add = [&](const char* option, std::string value) { pairs.emplace_back(option, std::move(value)); };
    if (frames) add("--frames", *frames);
    if (samplesPerPixel) add("--spp", std::to_string(*samplesPerPixel));
    // "{}" writes the shortest text that reads back to the same double.
    if (noiseThreshold) add("--noise-threshold", fmt::format("{}", *noiseThreshold));
    if (minSamplesPerPixel) add("--min-spp", std::to_string(*minSamplesPerPixel));
    if (timeLimitSeconds) add("--time-limit", fmt::format("{}", *timeLimitSeconds));
    if (resolution) add("--resolution", fmt::format("{}x{}", resolution->width, resolution->height));
    if (threads) add("--threads", std::to_string(*threads));
    if (seed) add("--seed", std::to_string(*seed));
    if (maxDepth) add("--max-depth", std::to_string(*maxDepth));
    if (output) add("--output", *output);
    if (view) add("--view", std::string(displayViewName(*view)));
    if (exposure) add("--exposure", fmt::format("{}", *exposure));
    if (denoise) add("--denoise", std::string(denoiseModeWord(*denoise)));
    if (gltfScene) add("--gltf-scene", *gltfScene);
    if (camera) add("--camera", *camera);
    if (animation) add("--animation", *animation);
    if (framesPerSecond) add("--fps", fmt::format("{}", *framesPerSecond));
    return pairs;
}

std::string SceneOverrides::toString() const {
    std::string text;
    for (const auto& [option, value] : options()) {
        if (!text.empty()) text += ' ';
        text += fmt::format("{} {}", option, quoted(value));
    }
    return text;
}

bool setOverride(SceneOverrides& overrides, std::string_view option, std::string_view value, std::string_view where) {
    if (option == "--spp") {
        overrides.samplesPerPixel = requireInteger<int>(where, option, value, 1, kMaxSamplesPerPixel);
    } else if (option == "--noise-threshold") {
        overrides.noiseThreshold = parseNoiseThreshold(value, fmt::format("{}{}", where, option));
    } else if (option == "--min-spp") {
        overrides.minSamplesPerPixel = requireInteger<int>(where, option, value, 1, kMaxSamplesPerPixel);
    } else if (option == "--time-limit") {
        overrides.timeLimitSeconds = parseTimeLimit(value, fmt::format("{}{}", where, option));
    } else if (option == "--resolution") {
        overrides.resolution = parseResolution(value, fmt::format("{}{}", where, option));
    } else if (option == "--threads") {
        overrides.threads = requireInteger<int>(where, option, value, 0, kMaxThreadsOverride);
    } else if (option == "--seed") {
        overrides.seed =
            requireInteger<std::uint64_t>(where, option, value, 0, std::numeric_limits<std::uint64_t>::max());
    } else if (option == "--max-depth") {
        overrides.maxDepth = requireInteger<int>(where, option, value, 0, kMaxDepthOverride);
    } else if (option == "-o" || option == "--output") {
        if (value.empty()) throw Error(fmt::format("{}{}: expected an output path, found nothing", where, option));
        if (const std::optional<std::string> problem = frameExtensionProblem(value))
            throw Error(fmt::format("{}{} \"{}\": {}", where, option, value, *problem));
        overrides.output = std::string(value);
    } else if (option == "--view") {
        overrides.view = parseDisplayViewOption(value, fmt::format("{}{}", where, option));
    } else if (option == "--exposure") {
        overrides.exposure = parseExposure(value, fmt::format("{}{}", where, option));
    } else if (option == "--denoise") {
        if (value != "on" && value != "off" && value != "temporal" && !value.empty())
            throw Error(fmt::format("{}{}: expected on, temporal or off, found \"{}\"", where, option, value));
        overrides.denoise = value == "off"        ? DenoiseMode::Off
                            : value == "temporal" ? DenoiseMode::Temporal
                                                  : DenoiseMode::EachFrame;
    } else if (option == "--frames") {
        parseFrameList(value, fmt::format("{}{}", where, option));  // only to report a bad list here
        overrides.frames = std::string(value);
    } else if (option == "--frame") {
        const auto frame = requireInteger<std::int32_t>(where, option, value, std::numeric_limits<std::int32_t>::min(),
                                                        std::numeric_limits<std::int32_t>::max());
        overrides.frames = std::to_string(frame);
    } else if (option == "--gltf-scene" || option == "--camera" || option == "--animation") {
        if (value.empty())
            throw Error(
                fmt::format("{}{}: expected a name or an index in the glTF file, found nothing", where, option));
        std::optional<std::string>& choice = option == "--gltf-scene" ? overrides.gltfScene
                                             : option == "--camera"   ? overrides.camera
                                                                      : overrides.animation;
        choice = std::string(value);
    } else if (option == "--fps") {
        overrides.framesPerSecond = parseFramesPerSecond(value, fmt::format("{}{}", where, option));
    } else {
        return false;
    }
    return true;
}

}  // namespace versor
