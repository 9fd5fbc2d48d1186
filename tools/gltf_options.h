// `--gltf-scene`, `--camera`, `--animation` and `--fps`, shared by the subcommands that read
// scene files: what to take from a glTF file. Given for a JSON scene, they are a usage error
// rather than silently ignored.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "renderer/scene/gltf/gltf_scene.h"

namespace versor::tools {

struct GltfOptions {
    std::optional<std::string> scene;
    std::optional<std::string> camera;
    std::optional<std::string> animation;
    std::optional<double> framesPerSecond;

    void attach(CLI::App& command);

    /// The choices for the scene file at `path`. Throws UsageError when one is given and `path`
    /// is not a .gltf or .glb.
    GltfChoices choicesFor(const std::string& path) const;
};

}  // namespace versor::tools
