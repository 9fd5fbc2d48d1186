// `versor render scene.json`: renders a scene file's frames (one for a still, all or some of an
// animation), with command-line overrides of its settings.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "tools/frame_selection.h"
#include "tools/override_options.h"

namespace versor::tools {

struct RenderCommand {
    std::string scenePath;
    FrameSelection selection;
    bool resume = false;
    /// --spp, --resolution, --threads, --seed, --max-depth, -o.
    OverrideOptions overrides;
    bool quiet = false;

    /// Adds the subcommand and its options to `app`.
    CLI::App* attach(CLI::App& app);
    /// Runs it; returns the process exit code. Throws versor::Error for the caller to report.
    int run() const;
};

}  // namespace versor::tools
