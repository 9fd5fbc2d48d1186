// `versor render scene.json`: renders a scene file's frames (one for a still, all or some of an
// animation), with command-line overrides of its settings.
#pragma once

#include <CLI/CLI.hpp>
#include <chrono>
#include <string>

#include "renderer/render/sequence_renderer.h"
#include "renderer/scene/scene.h"

#include "tools/frame_selection.h"
#include "tools/gltf_options.h"
#include "tools/override_options.h"

namespace versor::tools {

struct RenderCommand {
    std::string scenePath;
    FrameSelection selection;
    GltfOptions gltf;
    bool resume = false;
    /// --spp, --resolution, --threads, --seed, --max-depth, -o.
    OverrideOptions overrides;
    bool quiet = false;

    /// Adds the subcommand and its options to `app`.
    CLI::App* attach(CLI::App& app);
    /// Runs it; returns the process exit code. Throws versor::Error for the caller to report.
    int run() const;
};

/// Renders the frames of `scene` (read from `scenePath`) that `options` selects, with what
/// `versor render` prints on stderr: the opening line, a progress bar per frame, a line per frame
/// of an animation and the totals (their time counted from `start`), or with `quiet` nothing
/// but warnings. Ctrl-C stops it after keeping the frames written. Returns the exit code (0, or
/// 130 interrupted). Throws versor::Error as renderSequence does. `versor turntable` renders its
/// scene with it too.
int renderSceneFrames(const Scene& scene, const std::string& scenePath, const SequenceOptions& options, bool quiet,
                      std::chrono::steady_clock::time_point start);

}  // namespace versor::tools
