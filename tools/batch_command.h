// `versor batch scenes/*.json --job-file jobs.txt --shard 3/8`: renders many scene files in one
// run, or one shard of them, keeping going when a scene fails, with claims so that workers
// sharing an output folder never render the same frame, and a JSON report.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tools/override_options.h"

namespace versor::tools {

struct BatchCommand {
    std::vector<std::string> scenes;
    std::optional<std::string> jobFile;
    std::optional<std::string> shard;
    /// Read the batch from this plan file instead of planning it (renderer/batch/plan_file.h).
    std::optional<std::string> planFile;
    /// Plan the batch, write the plan here and render nothing.
    std::optional<std::string> writePlan;
    bool resume = false;
    std::optional<std::string> report;
    double claimTimeoutSeconds = 120;
    bool dryRun = false;
    /// With dryRun: a probe render per scene estimates its time (tools/batch_dry_run.h).
    bool estimate = false;
    std::optional<std::string> frames;
    /// --spp, --resolution, --threads, --seed, --max-depth, -o.
    OverrideOptions overrides;
    bool quiet = false;

    /// Adds the subcommand and its options to `app`.
    CLI::App* attach(CLI::App& app);
    /// Runs it; returns the exit code: 0 every frame done, 1 something failed, 2 the batch's
    /// input is wrong (nothing was written), 130 interrupted. Throws versor::Error (exit 1) for
    /// an output folder or report that cannot be written.
    int run() const;
};

}  // namespace versor::tools
