// `versor inspect scene.json`: prints, for each frame, its time and the interpolated quaternion,
// Euler angles and 4x4 object-to-world matrix of the camera and every object, and where each
// keyed rotation is against the great arc between its keys: for users debugging an animation (a
// table) and for tests and scripts (--json).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "tools/frame_selection.h"
#include "tools/gltf_options.h"

namespace versor::tools {

struct InspectCommand {
    std::string scenePath;
    FrameSelection selection;
    GltfOptions gltf;
    bool json = false;
    /// The Euler sequence each rotation is also printed in, named as scene files name it.
    std::string eulerOrder = "XYZ";
    std::string eulerConvention = "extrinsic";

    /// Adds the subcommand and its options to `app`.
    CLI::App* attach(CLI::App& app);
    /// Runs it; returns the process exit code. Throws versor::Error for the caller to report.
    int run() const;
};

}  // namespace versor::tools
