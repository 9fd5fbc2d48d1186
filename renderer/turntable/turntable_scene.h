// The turntable as an ordinary Versor scene document: the model (by a path relative to the
// scene file) spinning about the chosen axis, a fixed camera framing it, and a fixed studio
// (ground, key/fill/rim area lights, or an HDR environment instead of the lights). The result
// is a scene `versor render` renders the same way, for the user to tweak and render again.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "renderer/geometry/obj_loader.h"
#include "renderer/math/quaternion.h"
#include "renderer/math/vec3.h"
#include "renderer/turntable/model_bounds.h"
#include "renderer/turntable/turntable_background.h"
#include "renderer/turntable/turntable_framing.h"

namespace versor {

/// What the model stands on (--ground).
enum class TurntableGround {
    /// Nothing: the model floats in front of the background.
    None,
    /// A dark disk that takes the model's shadow and lights it a little from below.
    Disk,
    /// The same disk as a shadow catcher (scenes/README.md): the camera sees the background
    /// through it, and the model's shadow on it as alpha, for compositing a product shot.
    ShadowCatcher,
};

/// What the turntable is to be. Paths are written into the scene as given, so they must be
/// relative to the scene file's folder (or absolute).
struct TurntableSpec {
    /// The model object's name in the scene.
    std::string modelName = "model";
    /// The OBJ or glTF file, relative to the scene file.
    std::string modelPath;
    /// The model is a glTF file: its object is {"gltf": ...}, its materials are its own (clay
    /// only with `clay`), and it keeps its rest pose unless `playAnimation`.
    bool gltfModel = false;
    /// A glTF model's own animation plays while it turns, from frame 1.
    bool playAnimation = false;
    /// The output pattern, relative to the scene file (e.g. "model.####.exr").
    std::string outputPattern;
    /// An equirectangular environment map (relative to the scene file) that replaces the
    /// studio lights; none for the lights.
    std::optional<std::string> environmentMap;
    /// Frames 1..frames.
    int frames = 48;
    /// Turns over the frames (any non-zero number; negative turns clockwise seen from +axis).
    double turns = 1;
    Vec3 axis{0, 1, 0};
    /// The model's rotation before it spins: which of its axes is up, and any turn asked for.
    Quaternion rest = Quaternion::identity();
    double elevationDegrees = 20;
    double verticalFovDegrees = 30;
    /// The room left on the tightest side of the frame (FramingRequest::margin).
    double margin = 0.05;
    int width = 320;
    int height = 240;
    int samplesPerPixel = 32;
    /// Adaptive sampling's "noise_threshold" (0: off) and "min_spp", written into the film
    /// section when on (renderer/film/adaptive_settings.h, which this module may not include).
    double noiseThreshold = 0;
    std::optional<int> minSamplesPerPixel;
    /// Written as the output's "denoise": every frame denoised (true), or each with its
    /// neighbours too ("temporal", when `denoiseTemporal` is also set).
    bool denoise = false;
    bool denoiseTemporal = false;
    int maxDepth = 6;
    std::uint64_t seed = 1;
    /// Clay on every part even where the OBJ's MTL defines a material.
    bool clay = false;
    TurntableGround ground = TurntableGround::Disk;
    /// What the camera sees behind the model and ground; the lighting does not change with it.
    TurntableBackground background;
};

/// The document and what was decided on the way, for the command's messages. For a glTF model,
/// `model` holds its triangles placed in the file's own space (every node's mesh, at its rest
/// pose) and no materials.
struct TurntableScene {
    nlohmann::ordered_json document;
    ModelBounds bounds;
    TurntableFraming framing;
    /// The OBJ's material slots that get clay ("" is the slot of faces before any usemtl);
    /// every slot when the model has no MTL materials or clay was asked for.
    std::vector<std::string> claySlots;
    /// How many material slots the mesh has.
    std::size_t slotCount = 1;
};

/// The neutral grey-beige diffuse albedo of the clay material.
inline constexpr float kClayAlbedo[3] = {0.7f, 0.68f, 0.64f};
/// The ground's diffuse albedo: dark enough that the clay stands out from it (README.md,
/// "Turntables", has the figures measured).
inline constexpr float kGroundAlbedo[3] = {0.12f, 0.12f, 0.125f};
/// The studio's backdrop, the radiance of its uniform environment: a near-black blue-grey.
inline constexpr float kStudioBackdrop[3] = {0.035f, 0.037f, 0.042f};

/// Builds the turntable scene for `model` (read from `modelFile`, named in messages). Throws
/// versor::Error for a model without size (see modelBounds), and UsageError (the --elevation
/// given is bad for this model) for a camera elevation that would put it under the ground.
TurntableScene buildTurntableScene(const TurntableSpec& spec, const ObjFile& model, const std::string& modelFile);

}  // namespace versor
