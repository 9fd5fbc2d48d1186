#include "tools/gltf_options.h"

#include <fmt/format.h>

#include "renderer/core/usage_error.h"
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
        ->check(numberRange(1e-3, 1e4));
}

GltfChoices GltfOptions::choicesFor(const std::string& path) const {
    const std::pair<const char*, bool> given[] = {{"--gltf-scene", scene.has_value()},
                                                  {"--camera", camera.has_value()},
                                                  {"--animation", animation.has_value()},
                                                  {"--fps", framesPerSecond.has_value()}};
    if (!isGltfPath(path))
        for (const auto& [option, set] : given)
            if (set)
                throw UsageError(
                    fmt::format("{} applies to glTF files (.gltf, .glb), and {} is a scene file", option, path));
    GltfChoices choices;
    choices.scene = scene;
    choices.camera = camera;
    choices.animation = animation;
    if (framesPerSecond) choices.framesPerSecond = *framesPerSecond;
    return choices;
}

}  // namespace versor::tools
