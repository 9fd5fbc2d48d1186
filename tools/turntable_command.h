// `versor turntable model.obj`: from a model to a finished turntable in one command. Writes an
// ordinary scene file (kept, for the user to tweak and render again), renders it as `versor
// render` does, then makes a contact sheet and, when ffmpeg is installed, an MP4 or GIF preview.
#pragma once

#include <CLI/CLI.hpp>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace versor::tools {

struct TurntableCommand {
    std::string modelPath;
    int frames = 48;
    double turns = 1;
    std::string axis = "y";
    std::string up = "y";
    std::optional<std::string> rotate;
    double elevation = 20;
    double margin = 0.05;
    std::optional<double> fov;
    std::optional<double> focalLength;
    std::uint64_t seed = 1;
    int maxDepth = 6;
    std::string resolution = "320x240";
    int samplesPerPixel = 32;
    std::optional<std::string> noiseThreshold;
    bool denoise = false;
    bool denoiseTemporal = false;
    std::optional<int> minSamplesPerPixel;
    std::optional<std::string> output;
    std::optional<std::string> sceneOut;
    std::optional<std::string> environmentMap;
    bool clay = false;
    bool playAnimation = false;
    std::string ground = "disk";
    std::optional<std::string> background;
    std::optional<std::string> preview;
    bool noRender = false;
    bool force = false;
    std::size_t sheetFrames = 12;
    int sheetWidth = 1024;
    std::string view = "filmic";
    double exposure = 0;
    std::optional<int> threads;
    std::optional<std::string> timeLimit;
    bool quiet = false;

    /// Adds the subcommand and its options to `app`.
    CLI::App* attach(CLI::App& app);
    /// Runs it; returns the process exit code (0 done, also when a preview was asked for but
    /// ffmpeg is missing, which is a warning; 130 interrupted). Throws versor::Error for the
    /// caller to report.
    int run() const;
};

}  // namespace versor::tools
