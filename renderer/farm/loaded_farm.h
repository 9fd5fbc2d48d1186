// A farm folder read back for `versor farm status / recover / report`: its job record, the batch
// its tasks render (the plan written at submission, reconciled with the record), the task
// attempts' reports, and the state they make with the frames on disk and Slurm's queue.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "renderer/batch/batch_plan.h"
#include "renderer/farm/farm_job.h"
#include "renderer/farm/farm_state.h"
#include "renderer/farm/task_attempt.h"

namespace versor {

/// Receives a warning about a farm folder, without "warning:" (the caller says how to print it).
using FarmWarning = std::function<void(const std::string&)>;

/// The batch the tasks of `job` (in the folder `dir`) render: the plan written at submission
/// (plan.json), or for a folder of an older versor without one, the batch planned again. Either
/// way it is checked against the job's arguments now, so that a changed job list or scene is
/// said, not silently rendered: a plan planned again with another fingerprint, or a plan.json
/// whose jobs no longer match, is a warning; a plan.json of another batch than job.json records
/// throws FarmInputError (the folder was changed by hand). Throws BatchInputError, IoError.
BatchPlan reconcileJobPlan(const FarmJob& job, const std::filesystem::path& dir, const FarmWarning& warning);

/// The shards Slurm still has queued or running for any submission of `job`; none, with a
/// warning, when squeue is not there to ask or fails.
std::set<std::size_t> queuedShards(const FarmJob& job, const FarmWarning& warning);

struct LoadedFarm {
    /// The farm folder, absolute.
    std::filesystem::path dir;
    FarmJob job;
    BatchPlan plan;
    std::vector<TaskAttempt> attempts;
    FarmState state;
};

/// Reads the farm folder `dir` (relative to the current folder, or absolute). Throws
/// FarmInputError for a folder that is not a farm job's, and what readFarmJob, reconcileJobPlan
/// and readTaskAttempts throw.
LoadedFarm loadFarm(const std::string& dir, const FarmWarning& warning);

}  // namespace versor
