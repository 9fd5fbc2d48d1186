// `--frames LIST` and `--frame N`, shared by the subcommands that take them: the frames of a
// scene they choose, checked against its animation.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "renderer/scene/scene.h"

namespace versor::tools {

struct FrameSelection {
    std::optional<std::string> frames;
    std::optional<std::int32_t> frame;

    /// Adds --frames and --frame (mutually exclusive) to `command`, whose help says what it does
    /// with them: "Frames to <verb>".
    void attach(CLI::App& command, const std::string& verb);

    /// The chosen frames, ascending; empty when neither option was given (all frames). Throws
    /// UsageError for a bad list, a frame outside the animation, or frames of a still scene.
    std::vector<std::int32_t> resolve(const Scene& scene) const;
};

}  // namespace versor::tools
