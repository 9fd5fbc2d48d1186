// `versor batch --dry-run`: what a shard of a planned batch would render, job by job, without
// rendering it. With --resume, which frames are already complete (the run's own rule,
// frameAlreadyComplete()); with --estimate, how long the rest would take, from a probe render
// of each scene (renderer/batch/batch_estimate.h) that writes nothing.
#pragma once

#include <atomic>

#include "renderer/batch/batch_plan.h"
#include "renderer/batch/shard.h"

namespace versor::tools {

struct DryRunOptions {
    bool resume = false;
    bool estimate = false;
    /// Set on Ctrl-C: stops a probe.
    const std::atomic<bool>* cancel = nullptr;
};

/// Prints the shard's jobs on stdout (and a failing scene's located error on stderr, as the run
/// says it); returns the exit code the run would have for what is known without rendering: 0,
/// 1 when a scene fails to load, 130 when interrupted.
int printDryRun(const BatchPlan& plan, ShardSpec shard, const DryRunOptions& options);

}  // namespace versor::tools
