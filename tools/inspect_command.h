// `versor inspect scene.json`: prints, for each frame, its time and the interpolated quaternion
// and 4x4 object-to-world matrix of the camera and every object: for users debugging an
// animation (a table) and for tests and scripts (--json).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "tools/frame_selection.h"

namespace versor::tools {

struct InspectCommand {
    std::string scenePath;
    FrameSelection selection;
    bool json = false;

    /// Adds the subcommand and its options to `app`.
    CLI::App* attach(CLI::App& app);
    /// Runs it; returns the process exit code. Throws versor::Error for the caller to report.
    int run() const;
};

}  // namespace versor::tools
