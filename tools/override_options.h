// The command-line options that override a scene's settings (--spp, --noise-threshold, --min-spp,
// --resolution, --threads, --seed, --max-depth, -o, --view, --exposure, --denoise, --denoise-temporal), declared once
// for `versor render`, `versor batch` and `versor farm submit`, so that their names, limits and
// help agree and the farm passes them on to the batch it writes into its script exactly as given.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "renderer/scene/scene_overrides.h"
#include "renderer/sequence/frame_file_format.h"

namespace versor::tools {

/// A CLI11 check that an output path names a frame format Versor writes (`allowed` of them,
/// renderer/sequence/frame_file_format.h), so that `-o out.gif` is a bad command line (exit 2)
/// saying which extensions are accepted.
CLI::Validator frameFileValidator(FrameFormats allowed = FrameFormats::Any);

/// A CLI11 check that a --noise-threshold value is above 0 and at most kMaxNoiseThreshold (NaN
/// too is a bad command line, exit 2).
CLI::Validator noiseThresholdValidator();

/// A CLI11 check that a --time-limit value is above 0 and at most kMaxTimeLimitSeconds (exit 2
/// otherwise).
CLI::Validator timeLimitValidator();

/// A CLI11 check that a --view value names a view, with a did-you-mean (exit 2 otherwise).
CLI::Validator displayViewValidator();

struct OverrideOptions {
    std::optional<int> samplesPerPixel;
    std::optional<std::string> noiseThreshold;
    std::optional<int> minSamplesPerPixel;
    std::optional<std::string> timeLimit;
    std::optional<std::string> resolution;
    std::optional<int> threads;
    std::optional<std::uint64_t> seed;
    std::optional<int> maxDepth;
    std::optional<std::string> output;
    std::optional<std::string> view;
    std::optional<double> exposure;
    bool denoise = false;
    bool denoiseTemporal = false;

    /// Adds the thirteen options to `command`, with `threadsHelp` and `outputHelp` as the help of
    /// --threads and -o/--output (which mean a little different things per subcommand).
    void attach(CLI::App& command, const std::string& threadsHelp, const std::string& outputHelp);
    /// The overrides the options given set. Throws UsageError for a bad --resolution, or a
    /// --min-spp above --spp.
    SceneOverrides sceneOverrides() const;
    /// The options given as (option, value) pairs for `versor batch`, in a fixed order:
    /// --spp, --noise-threshold, --min-spp, --time-limit, --resolution, --threads, --seed, --max-depth, -o, --view,
    /// --exposure, --denoise, --denoise-temporal (the last two with the value "on", as a batch job
    /// line writes --denoise).
    std::vector<std::pair<std::string, std::string>> arguments() const;
};

}  // namespace versor::tools
