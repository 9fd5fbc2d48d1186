// `versor render scene.json`: renders a scene file's frames (one for a still, all or some of an
// animation), with command-line overrides of its settings.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>

#include "renderer/scene/scene_overrides.h"
#include "tools/frame_selection.h"

namespace versor::tools {

struct RenderCommand {
    std::string scenePath;
    FrameSelection selection;
    bool resume = false;
    std::optional<int> samplesPerPixel;
    std::optional<std::string> resolution;
    std::optional<int> threads;
    std::optional<std::uint64_t> seed;
    std::optional<int> maxDepth;
    std::optional<std::string> output;
    bool quiet = false;

    /// The scene settings the options above replace. Throws versor::Error for a bad
    /// --resolution.
    SceneOverrides sceneOverrides() const;
    /// Adds the subcommand and its options to `app`.
    CLI::App* attach(CLI::App& app);
    /// Runs it; returns the process exit code. Throws versor::Error for the caller to report.
    int run() const;
};

}  // namespace versor::tools
