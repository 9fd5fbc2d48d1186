// `versor farm submit|status|recover|report`: a batch rendered as a Slurm array job, one array
// task per shard, all writing into one shared output folder; then what is missing or failed,
// resubmitting only those shards, and one merged report. renderer/farm/ holds the logic.
#pragma once

#include <CLI/CLI.hpp>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tools/override_options.h"

namespace versor::tools {

struct FarmCommand {
    // submit: the batch, as `versor batch` takes it.
    std::vector<std::string> scenes;
    std::optional<std::string> jobFile;
    std::optional<std::string> frames;
    /// --spp, --resolution, --threads, --seed, --max-depth, -o.
    OverrideOptions overrides;
    std::optional<double> claimTimeoutSeconds;
    // submit: the job.
    std::size_t shards = 0;
    std::optional<std::string> farmDir;
    std::optional<std::string> name;
    std::optional<std::string> versorPath;
    std::optional<std::string> partition;
    std::optional<std::size_t> maxRunning;
    std::optional<std::string> timeLimit;
    std::vector<std::string> sbatchArguments;
    bool dryRun = false;
    // status, recover, report: the farm folder.
    std::string dir;
    std::optional<std::string> jsonPath;
    std::optional<std::string> htmlPath;

    /// Adds `farm` and its four subcommands to `app`.
    CLI::App* attach(CLI::App& app);
    /// Runs the subcommand given; returns the exit code: 0 done (status, report: every frame
    /// complete), 3 (status, report) not every frame complete yet, 2 bad input (nothing
    /// submitted), 1 anything else failed (sbatch, a report that cannot be read).
    int run() const;

    CLI::App* submitApp = nullptr;
    CLI::App* statusApp = nullptr;
    CLI::App* recoverApp = nullptr;
    CLI::App* reportApp = nullptr;
};

}  // namespace versor::tools
