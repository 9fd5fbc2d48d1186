// A glTF 2.0 file as a Versor scene: its node hierarchy placed as objects (each mesh primitive
// one shared prototype), its materials, its animations as tracks, its first camera and its
// KHR_lights_punctual lights; what the file does not give (a camera, lights, the resolution)
// is filled in as scenes/README.md, "glTF files", says.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "renderer/core/usage_error.h"
#include "renderer/scene/scene.h"

namespace versor {

/// What may be chosen in a glTF file, each by index or by name.
struct GltfChoices {
    /// The scene to render; the file's default scene (or its first) when empty.
    std::optional<std::string> scene;
    /// The animation to play; every animation together (as glTF viewers play them) when empty.
    std::optional<std::string> animation;
    /// False: no animation plays, every node keeps its own transform (a still of the rest pose).
    bool playAnimations = true;
    /// The camera's name or index; the first camera met walking the scene when empty.
    std::optional<std::string> camera;
    /// Keyframe times are seconds; frame f is at time (f - frameAtTimeZero) / framesPerSecond.
    double framesPerSecond = 24.0;
    double frameAtTimeZero = 0.0;
    /// Set when a scene file places the glTF as an object: its root nodes are placed relative to
    /// this, and only its meshes, materials and animation are read (the scene file has its own
    /// camera, lights and frame range).
    std::shared_ptr<const AnimatedTransform> placement;
};

/// A choice (GltfChoices' scene, animation or camera) the file has nothing for. what() is
/// "--animation walk: <reason>", for the command line; reason() the part a scene file's place
/// puts after its own location ("walk.glb has no animation of that name or index; it has ...").
class GltfChoiceError : public UsageError {
public:
    GltfChoiceError(const std::string& option, const std::string& choice, std::string reason)
        : UsageError(option + " " + choice + ": " + reason), m_option(option), m_reason(std::move(reason)) {}
    /// "--gltf-scene", "--animation" or "--camera".
    const std::string& option() const { return m_option; }
    const std::string& reason() const { return m_reason; }

private:
    std::string m_option;
    std::string m_reason;
};

/// Loads the .gltf or .glb file at `path`. Throws IoError for an unreadable file and SceneError,
/// naming the file and the JSON pointer, for everything wrong in it; warns for what it leaves out
/// (skins, morph targets, unsupported extensions), each warning naming what is rendered instead.
/// The file and every file it read become inputs of the run (core/run_inputs.h).
Scene loadGltfScene(const std::string& path, const GltfChoices& choices = {});

/// Every mesh of the glTF's scene at its rest pose (no animation), placed in the file's space, as
/// one mesh of positions and triangles (for framing a turntable). Throws as loadGltfScene.
TriangleMesh gltfRestPoseMesh(const std::string& path);

/// True for a path whose extension is .gltf or .glb (any case).
bool isGltfPath(const std::string& path);

}  // namespace versor
