#include "tools/gltf_options.h"

#include "renderer/core/usage_error.h"
#include "renderer/scene/scene_overrides.h"
#include "tools/number_range.h"

namespace versor::tools {

void GltfOptions::attach(CLI::App& command) {
    command.add_option("--gltf-scene", scene,
                       "glTF files: the scene to render, by name or index (default: the file's "
                       "default scene)");
    command.add_option("--camera", camera,
                       "glTF files: the camera, by name or index (default: the first; without "
                       "one, the model is framed)");
    command.add_option("--animation", animation,
                       "glTF files: the animation to play, by name or index (default: all of them together)");
    command.add_option("--fps", framesPerSecond, "glTF files: frames per second of the animation (default 24)")
        ->check(numberRange(kMinFramesPerSecond, kMaxFramesPerSecond));
}

GltfChoices GltfOptions::choicesFor(const std::string& path) const {
    // Through SceneOverrides, as a batch job line's choices go, for the same check and message.
    SceneOverrides choices;
    choices.gltfScene = scene;
    choices.camera = camera;
    choices.animation = animation;
    choices.framesPerSecond = framesPerSecond;
    try {
        return choices.gltfChoicesFor(path);
    } catch (const Error& e) {
        throw UsageError(e.what());
    }
}

}  // namespace versor::tools
