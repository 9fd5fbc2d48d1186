// Submitting a batch as a farm job, and resubmitting the shards of one that are not complete:
// the sequence behind `versor farm submit` and `versor farm recover`. Everything is checked
// before anything is written, and the folder is written in full (plan, script, job record)
// before sbatch runs, so a failed sbatch leaves a folder `recover` can submit.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "renderer/batch/batch_plan.h"
#include "renderer/farm/farm_job.h"
#include "renderer/farm/loaded_farm.h"

namespace versor {

/// What `versor farm submit` asks for; messages name the options (--shards, --name, ...).
struct FarmSubmitRequest {
    /// The batch, with paths as given: relative scene and job-file paths are made absolute
    /// against `workdir`.
    FarmBatchArguments batch;
    std::size_t shards = 1;
    /// --name: the job's name; default the batch's fingerprint.
    std::optional<std::string> name;
    /// --farm-dir: the job's folder; default farm/<name>.
    std::optional<std::string> farmDir;
    /// --versor: the executable the tasks run; default the running one (/proc/self/exe).
    std::optional<std::string> versor;
    FarmSlurmSettings slurm;
    /// The folder every task works in, absolute: the submitter's current folder. Every relative
    /// path of the request is taken from it.
    std::filesystem::path workdir;
};

/// A job checked and ready to be written and submitted.
struct PreparedFarmJob {
    FarmJob job;
    /// The job's folder, absolute.
    std::filesystem::path dir;
    BatchPlan plan;
    /// The array job script (job_script.h).
    std::string script;
    /// The --array value of every shard.
    std::string array;
};

/// Plans the batch and checks the request, writing nothing. Throws BatchInputError for a bad
/// batch, FarmInputError for more shards than frames, a bad name, a folder path with spaces, a
/// folder that already holds a job or a --versor that is not executable.
PreparedFarmJob prepareFarmJob(const FarmSubmitRequest& request);

/// Writes the job's folder (reports/, logs/, plan.json, job.sbatch, job.json) and submits the
/// whole array with sbatch, then records the submission in job.json. Returns Slurm's job id.
/// Throws versor::Error when sbatch is not on PATH (before anything is written) or fails (the
/// message then says the folder is ready for `versor farm recover`).
std::string submitFarmJob(PreparedFarmJob& prepared);

/// The shards of `farm` to resubmit, and their --array value (empty when there is none).
struct FarmRecovery {
    std::vector<std::size_t> shards;
    std::string array;
};

/// The shards of `farm` neither complete nor queued. Throws FarmInputError when there are some
/// but the folder has no job script to resubmit.
FarmRecovery planRecovery(const LoadedFarm& farm);

/// Submits `recovery`'s shards with the job's script and records it in job.json. Returns Slurm's
/// job id. Throws versor::Error when sbatch fails.
std::string resubmitShards(LoadedFarm& farm, const FarmRecovery& recovery);

}  // namespace versor
