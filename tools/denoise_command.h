// `versor denoise IN.exr -o OUT.exr`: denoises a frame again from what a render with --denoise
// (or "denoise": true) wrote into it, the two halves' colours, the variance and the features,
// keeping every other channel and the header's metadata. A file without those channels is an
// error that names the missing ones.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

namespace versor::tools {

struct DenoiseCommand {
    std::string input;
    std::string output;
    std::optional<int> threads;
    bool quiet = false;

    /// Adds the subcommand and its options to `app`.
    CLI::App* attach(CLI::App& app);
    /// Runs it; returns the process exit code. Throws versor::Error for the caller to report.
    int run() const;
};

}  // namespace versor::tools
