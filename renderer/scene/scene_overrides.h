// Settings given outside a scene file that replace the file's own: the command line of
// `versor render` and `versor batch`, and the per-job options of a batch job file (which also
// make the choices in a glTF file that `versor render` takes as --gltf-scene, --camera,
// --animation and --fps). One struct so that every place that overrides a scene does it the
// same way, with the same limits and the same messages.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "renderer/scene/gltf/gltf_scene.h"
#include "renderer/scene/scene.h"

namespace versor {

/// The most samples per pixel an override may ask for (the scene loader's limit too).
inline constexpr int kMaxSamplesPerPixel = 1 << 24;
/// The most worker threads an override may ask for.
inline constexpr int kMaxThreadsOverride = 4096;
/// The deepest path an override may ask for.
inline constexpr int kMaxDepthOverride = 1024;

/// An image size, both sides from 1 to kMaxImageSide.
struct Resolution {
    int width = 0;
    int height = 0;

    bool operator==(const Resolution&) const = default;
};

/// "WxH" (or "WXH") as two positive integers of at most kMaxImageSide. Throws Error naming
/// `origin`: `--resolution: expected WIDTHxHEIGHT such as 640x480, each side 1 to 65536, found
/// "8x"`.
Resolution parseResolution(std::string_view text, std::string_view origin = "--resolution");

/// The view called `text` ("standard", "filmic"). Throws Error naming `origin`: `--view: no view
/// "filmc"; did you mean "filmic"?`.
DisplayView parseDisplayViewOption(std::string_view text, std::string_view origin = "--view");

/// An exposure in stops, a finite number within +-kMaxExposureStops. Throws Error naming
/// `origin`: `--exposure: expected a number of stops from -64 to 64, found "nan"`.
double parseExposure(std::string_view text, std::string_view origin = "--exposure");

/// A noise threshold for adaptive sampling, a relative standard error above 0 and at most
/// kMaxNoiseThreshold. Throws Error naming `origin`: `--noise-threshold: expected a relative
/// standard error above 0 and at most 1, such as 0.02, found "nan"`.
double parseNoiseThreshold(std::string_view text, std::string_view origin = "--noise-threshold");

/// The most a time limit may be: a year, in seconds.
inline constexpr double kMaxTimeLimitSeconds = 366.0 * 24 * 3600;

/// A time limit in seconds, above 0 and at most kMaxTimeLimitSeconds. Throws Error naming
/// `origin`: `--time-limit: expected seconds above 0 and at most 31622400, such as 600, found "0"`.
double parseTimeLimit(std::string_view text, std::string_view origin = "--time-limit");

/// The fewest and most frames per second --fps takes.
inline constexpr double kMinFramesPerSecond = 1e-3;
inline constexpr double kMaxFramesPerSecond = 1e4;

/// Frames per second of a glTF file's animation, from kMinFramesPerSecond to kMaxFramesPerSecond.
/// Throws Error naming `origin`: `--fps: expected frames per second from 0.001 to 10000, such as
/// 24, found "0"`.
double parseFramesPerSecond(std::string_view text, std::string_view origin = "--fps");

/// Overrides of a scene's settings; an empty field leaves the scene's value.
struct SceneOverrides {
    /// With adaptive sampling, the most samples a pixel takes.
    std::optional<int> samplesPerPixel;
    /// Adaptive sampling's threshold and fewest samples per pixel (renderer/film/adaptive_settings.h).
    std::optional<double> noiseThreshold;
    std::optional<int> minSamplesPerPixel;
    /// Seconds a frame may take (RenderSettings::timeLimitSeconds).
    std::optional<double> timeLimitSeconds;
    std::optional<Resolution> resolution;
    std::optional<int> threads;
    std::optional<std::uint64_t> seed;
    std::optional<int> maxDepth;
    /// The output path or pattern, used as given (the caller resolves a relative one).
    std::optional<std::string> output;
    /// The display view and exposure (stops) of the pictures made of the render.
    std::optional<DisplayView> view;
    std::optional<double> exposure;
    /// Denoise the frames, or not (OutputSettings::denoise).
    std::optional<DenoiseMode> denoise;
    /// A frame list ("1-24x2"; renderer/sequence/frame_list.h), kept as text so messages can
    /// quote it. Not applied by applyTo(): the caller resolves it against the animation.
    std::optional<std::string> frames;
    /// What to take from a glTF file (GltfChoices): its scene, camera and animation, each by name
    /// or index, and the animation's frames per second. Not applied by applyTo(): they choose what
    /// is loaded (gltfChoicesFor()).
    std::optional<std::string> gltfScene;
    std::optional<std::string> camera;
    std::optional<std::string> animation;
    std::optional<double> framesPerSecond;

    /// Writes every set field but `frames` and the glTF choices into `scene`.
    void applyTo(Scene& scene) const;

    /// The glTF choices to load the scene file at `scenePath` with. Throws Error (prefixed with
    /// `where`) when one is set and the file is not a .gltf or .glb, where it would mean nothing:
    /// `--camera applies to glTF files (.gltf, .glb), and a.json is a scene file`.
    GltfChoices gltfChoicesFor(const std::string& scenePath, std::string_view where = "") const;

    /// These overrides, with each field that is empty here taken from `defaults`.
    SceneOverrides over(const SceneOverrides& defaults) const;

    /// Whether no field is set.
    bool empty() const;

    /// Throws Error (prefixed with `where`) when both --min-spp and --spp are set and the minimum
    /// is above the maximum. (A --min-spp above a scene's own spp means spp:
    /// AdaptiveSettings::minSamples.)
    void checkSampleCounts(std::string_view where = "") const;

    /// The set fields as (option, value) pairs in a fixed order, each of which setOverride()
    /// reads back to the same field: (--frames, 1-24x2), (--spp, 16), (--output, out/a.####.exr).
    std::vector<std::pair<std::string, std::string>> options() const;

    /// options() as one command line, e.g. `--frames 1-24x2 --spp 16 --resolution 32x32` (a value
    /// with a space or quote is double-quoted); "" when empty. Equal overrides give equal text, so
    /// it can be hashed into a fingerprint.
    std::string toString() const;

    bool operator==(const SceneOverrides&) const = default;
};

/// Sets the field of `overrides` that the command-line option `option` names ("--spp",
/// "--noise-threshold", "--min-spp", "--time-limit", "--resolution", "--threads", "--seed",
/// "--max-depth", "-o" or "--output", "--view", "--exposure", "--denoise" (on, temporal or off; "" for
/// on, the flag's form), "--frames", "--frame", "--gltf-scene", "--camera", "--animation", "--fps") from its
/// text, checking it as `versor render` does. Returns false for an option that is not one of
/// these (nothing is set). Throws Error for a bad value, e.g. `--spp: expected
/// an integer from 1 to 16777216, found "0"`; `where` (e.g. "jobs.txt:3: ") prefixes the message.
bool setOverride(SceneOverrides& overrides, std::string_view option, std::string_view value,
                 std::string_view where = "");

}  // namespace versor
