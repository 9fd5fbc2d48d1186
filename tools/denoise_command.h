// `versor denoise IN.exr -o OUT.exr`: denoises a frame again from what a render with --denoise
// (or "denoise": true) wrote into it, the two halves' colours, the variance and the features,
// keeping every other channel and the header's metadata. A file without those channels is an
// error that names the missing ones.
// `versor denoise --temporal FRAME.exr... -o OUT.####.exr`: denoises frames of one sequence each
// with its neighbours (renderer/denoise/sequence_denoiser.h), as --denoise-temporal does after a
// render: for a sequence a batch or a farm rendered with --denoise-temporal in pieces, or again.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

namespace versor::tools {

struct DenoiseCommand {
    std::vector<std::string> inputs;
    std::string output;
    bool temporal = false;
    std::optional<int> threads;
    bool quiet = false;

    /// Adds the subcommand and its options to `app`.
    CLI::App* attach(CLI::App& app);
    /// Runs it; returns the process exit code. Throws versor::Error for the caller to report.
    int run() const;

private:
    int runTemporal() const;
};

}  // namespace versor::tools
