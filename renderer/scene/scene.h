// The scene as plain data: what the loader produces from a scene file and what the renderer
// turns into Embree geometry, lights and a camera for each frame. Nothing here refers to JSON or
// to Embree.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "renderer/animation/animated_transform.h"
#include "renderer/film/adaptive_settings.h"
#include "renderer/film/film.h"
#include "renderer/geometry/triangle_mesh.h"
#include "renderer/image/display_transform.h"
#include "renderer/image/exr_writer.h"
#include "renderer/image/image.h"
#include "renderer/integrator/camera.h"
#include "renderer/integrator/material.h"
#include "renderer/math/quaternion.h"
#include "renderer/math/rgb.h"
#include "renderer/math/trs_transform.h"
#include "renderer/math/vec3.h"

namespace versor {

/// A mesh loaded once and shared by every object that names the same file or shape.
struct MeshAsset {
    /// The file path or the built-in shape name it was made from (the sharing key).
    std::string source;
    TriangleMesh mesh;
    /// For each material slot of the mesh, the material an OBJ's MTL defines for it, if any
    /// (an index into Scene::materials).
    std::vector<std::optional<std::size_t>> slotMaterials;
};

/// One placed copy of a mesh.
struct SceneObject {
    std::string name;
    /// Index into Scene::meshes.
    std::size_t mesh = 0;
    /// The material of each of the mesh's slots (indices into Scene::materials).
    std::vector<std::size_t> slotMaterials;
    /// Where the object is at every frame (constant for a still object).
    AnimatedTransform worldFromObject;
    /// Camera rays that hit it see the background behind it, and the shadows it receives
    /// become the pixel's alpha; every other ray sees its material (scenes/README.md).
    bool shadowCatcher = false;
};

struct CameraSettings {
    /// Position and rotation at every frame; the scale is always 1. The camera looks down its
    /// local -z.
    AnimatedTransform worldFromCamera;
    double verticalFovDegrees = 40.0;
    ThinLens lens;
    /// Above 0: an orthographic camera whose image is this tall in scene units (Camera).
    double orthographicHeight = 0.0;
};

/// The largest image side a scene or the command line may ask for.
inline constexpr int kMaxImageSide = 65536;

/// Whether and how the frames are denoised.
enum class DenoiseMode {
    Off,
    /// Each frame by itself, as it is written.
    EachFrame,
    /// Each frame as it is written, then, once every frame of the sequence is on disk, each
    /// again with the samples of its neighbouring frames added (which needs the motion AOV).
    Temporal,
};

/// The word a job line's --denoise gives a mode: off, on (each frame) or temporal.
inline std::string_view denoiseModeWord(DenoiseMode mode) {
    return mode == DenoiseMode::Off ? "off" : mode == DenoiseMode::EachFrame ? "on" : "temporal";
}

struct OutputSettings {
    int width = 640;
    int height = 480;
    /// Samples per pixel; with adaptive sampling, the most a pixel takes.
    int samplesPerPixel = 64;
    /// Adaptive sampling ("noise_threshold", "min_spp"); off unless a threshold is given.
    AdaptiveSettings adaptive;
    /// The frame path, resolved against the scene file's folder: an EXR, or a picture (.png,
    /// .jpg, .tif; renderer/sequence/frame_file_format.h) through `display`. For an animation, a
    /// pattern whose run of '#' (or %04d) is the frame number (renderer/sequence/output_pattern.h).
    std::string path;
    ExrPixelType pixelType = ExrPixelType::Half;
    ExrCompression compression = ExrCompression::Zip;
    /// The AOVs written beside R, G, B, A.
    FilmOptions aovs;
    /// Also write a PNG through `display` beside each EXR frame (a picture frame has none).
    bool preview = false;
    /// The view and exposure of every picture made of the render: picture frames and previews.
    DisplayOptions display;
    /// Denoise each frame ("denoise": true, --denoise; renderer/denoise/nfor_denoiser.h), or each
    /// with its neighbours' samples ("denoise": "temporal", --denoise-temporal;
    /// renderer/denoise/sequence_denoiser.h): the film then keeps what the denoiser reads
    /// (filmOptionsOf), and R, G, B are the denoised colour.
    DenoiseMode denoise = DenoiseMode::Off;
};

/// The fewest samples per pixel a denoised frame takes: two in each of the two halves the
/// denoiser compares (isFirstHalfSample gives samples 0 and 1 to the first, 2 and 3 to the second).
inline constexpr int kMinDenoiseSamplesPerPixel = 4;

/// What the film accumulates for `output`: its AOVs, and with `denoise` the albedo, normal,
/// depth, variance and the two halves' colours as well, and the motion for a temporal one.
inline FilmOptions filmOptionsOf(const OutputSettings& output) {
    FilmOptions options = output.aovs;
    if (output.denoise != DenoiseMode::Off)
        options.albedo = options.normal = options.depth = options.variance = options.halves = options.halfChannels =
            true;
    if (output.denoise == DenoiseMode::Temporal) options.motion = true;
    return options;
}

struct RenderSettings {
    int maxDepth = 8;
    std::uint64_t seed = 0;
    /// Russian roulette may end paths from this many bounces on.
    int russianRouletteStartDepth = 3;
    /// Worker threads; 0 means all.
    int threads = 0;
    /// Seconds a frame may take (`--time-limit`; 0: no limit): FrameRenderOptions::timeLimitSeconds.
    double timeLimitSeconds = 0;
    /// Every frame uses the same random numbers (frame 0's) instead of its own: the noise stands
    /// still on a turntable. Off by default; for tests and for noise that must not flicker.
    bool frozenNoise = false;
};

/// When the shutter is open, in frames relative to the frame being rendered (open < close; both
/// 0 for no motion blur): [-0.25, 0.25] is a half-frame shutter centred on the frame.
struct ShutterSettings {
    double open = 0;
    double close = 0;

    bool isOpen() const { return close > open; }
};

/// The most frames an animation may have (last_frame - first_frame + 1): a million, over 11
/// hours at 24 fps. Every tool lists a sequence's frames (its output paths, a batch's plan and
/// report, inspect), so a typo of a billion frames is refused when the scene is read instead of
/// running out of memory.
inline constexpr std::int64_t kMaxAnimationFrames = 1'000'000;

/// The frames of an animation. Keys are given in frames; frame f is at time
/// t = (f - firstFrame) / (lastFrame - firstFrame), 0 for a one-frame animation.
struct AnimationSettings {
    /// False for a still scene (no "animation" section): one frame, numbered firstFrame (0),
    /// written to the plain output path.
    bool animated = false;
    std::int32_t firstFrame = 0;
    std::int32_t lastFrame = 0;
    double framesPerSecond = 24;
    ShutterSettings shutter;

    /// The time in [0, 1] of `frame` (see above).
    double timeOf(double frame) const {
        return lastFrame == firstFrame ? 0.0 : (frame - firstFrame) / double(lastFrame - firstFrame);
    }
};

/// A point light radiating `intensity` (W/sr) equally in every direction.
struct PointLightSettings {
    Vec3 position;
    Rgb intensity;
};

/// A point light pointing along unit `direction`, radiating `intensity` (W/sr) on its axis and
/// inside the cone of half-angle innerAngle, falling off to zero at outerAngle (radians).
struct SpotLightSettings {
    Vec3 position;
    Vec3 direction;
    Rgb intensity;
    double innerAngle = 0.0;
    double outerAngle = 0.0;
};

/// A sphere of `radius` around `position` whose surface emits `radiance` (W/(m^2 sr))
/// outwards; hidden from camera rays if not cameraVisible.
struct SphereLightSettings {
    Vec3 position;
    double radius = 0.0;
    Rgb radiance;
    bool cameraVisible = true;
};

/// A disc of `radius` around `position` facing unit `direction`, emitting `radiance`
/// (W/(m^2 sr)) from that face, or from both if twoSided; hidden from camera rays if not
/// cameraVisible.
struct DiskLightSettings {
    Vec3 position;
    Vec3 direction;
    double radius = 0.0;
    Rgb radiance;
    bool twoSided = false;
    bool cameraVisible = true;
};

/// A light from infinitely far away travelling along `direction`, giving `irradiance` (W/m^2)
/// on a surface facing it; from a disc `angularDiameter` (radians) across, or parallel if 0.
struct DirectionalLightSettings {
    Vec3 direction;
    Rgb irradiance;
    double angularDiameter = 0.0;
};

/// Radiance arriving from infinitely far away: a constant colour, or an equirectangular image
/// scaled by `intensity` and turned by `rotation`; hidden from camera rays if not cameraVisible.
struct EnvironmentSettings {
    Rgb color{0, 0, 0};
    std::optional<Image> image;
    std::string imagePath;
    float intensity = 1.0f;
    Quaternion rotation = Quaternion::identity();
    /// False: camera rays that miss see black, while every other ray still sees (and is lit
    /// by) the environment.
    bool cameraVisible = true;
    /// What camera rays that miss see instead of the environment, which still lights the scene.
    std::optional<Rgb> background;
};

struct Scene {
    /// The scene file, as the user named it (for messages and metadata).
    std::string sourcePath;
    /// A hash of the scene file's bytes (hex), recorded in every frame it renders.
    std::string sourceHash;
    /// Every other file the scene read (meshes, their MTL libraries, textures, environment
    /// maps), once each, so `--resume` can tell when one has changed since a frame was written.
    std::vector<std::string> inputFiles;
    CameraSettings camera;
    OutputSettings output;
    RenderSettings render;
    AnimationSettings animation;
    std::vector<Material> materials;
    std::vector<MeshAsset> meshes;
    std::vector<SceneObject> objects;
    std::vector<PointLightSettings> pointLights;
    std::vector<SpotLightSettings> spotLights;
    std::vector<SphereLightSettings> sphereLights;
    std::vector<DiskLightSettings> diskLights;
    std::vector<DirectionalLightSettings> directionalLights;
    EnvironmentSettings environment;
};

}  // namespace versor
