// The folder of one farm job and its record, job.json: what was asked (the batch's arguments,
// the shard count, the Slurm settings), the fingerprint of the batch it planned, and every
// submission made for it (the first and each recovery) with its Slurm job id. Everything
// `versor farm status / recover / report` knows comes from this file, the per-task reports under
// reports/ and the frames on disk, never from memory of a process.
//
//     farm/<name>/job.json      this record (written atomically)
//     farm/<name>/job.sbatch    the array job script (job_script.h)
//     farm/<name>/plan.json     the batch, planned once at submission (renderer/batch/plan_file.h):
//                               the tasks read it instead of each loading every scene to plan
//     farm/<name>/reports/      one batch report per task attempt: <arrayjob>_<task>.json
//     farm/<name>/logs/         sbatch --output/--error of every task: <arrayjob>_<task>.out/.err
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "renderer/batch/job_list.h"
#include "renderer/scene/scene_overrides.h"

namespace versor {

/// The arguments of `versor batch` that make up the job, kept apart so that the farm can both
/// write them into the script and plan the same batch itself. Scene and job-file paths are
/// absolute (made so at submission); a relative output path is relative to FarmJob::workdir.
struct FarmBatchArguments {
    /// Scene files, folders or globs.
    std::vector<std::string> scenes;
    /// A job file, if any.
    std::optional<std::string> jobFile;
    /// Overrides for every job, as option and value ("--spp", "4"), in the order given; options
    /// are those of setOverride() (renderer/scene/scene_overrides.h) and ("--denoise-temporal",
    /// "on"), the batch's flag.
    std::vector<std::pair<std::string, std::string>> overrides;
    /// `versor batch --claim-timeout`, seconds, if given.
    std::optional<double> claimTimeoutSeconds;

    /// The arguments for `versor batch`, without the shard, report and resume options.
    std::vector<std::string> toArguments() const;
    /// The jobs these arguments name (renderer/batch/job_list.h). Throws BatchInputError.
    std::vector<BatchJob> jobs() const;
    /// The command line's overrides. Throws BatchInputError for a bad option or value.
    SceneOverrides sceneOverrides() const;

    bool operator==(const FarmBatchArguments&) const = default;
};

/// Scheduler settings of the job's script and array.
struct FarmSlurmSettings {
    std::optional<std::string> partition;
    /// `--time`, in any form sbatch takes ("30", "1:00:00", "2-00:00:00").
    std::optional<std::string> timeLimit;
    /// The array's concurrency limit (`--array=...%K`), if any.
    std::optional<std::size_t> maxRunning;
    /// More sbatch options, each one argument ("--mem=4G", "--qos=low"), written into the
    /// script as #SBATCH lines so that every resubmission has them too.
    std::vector<std::string> extraArguments;

    bool operator==(const FarmSlurmSettings&) const = default;
};

/// One sbatch call made for the job.
struct FarmSubmission {
    /// Slurm's job id of the array (sbatch --parsable).
    std::string jobId;
    /// The array indices submitted, as given to --array without the limit ("0-3", "1,3").
    std::string array;
    /// "submit" or "recover".
    std::string kind;
    /// UTC, ISO 8601.
    std::string submitted;

    bool operator==(const FarmSubmission&) const = default;
};

/// The record of a farm job (job.json).
struct FarmJob {
    /// The job's name (Slurm's --job-name is "versor-<name>").
    std::string name;
    /// The absolute path of the versor executable every task runs.
    std::string versor;
    /// The folder every task works in (the submitter's current folder, absolute).
    std::string workdir;
    FarmBatchArguments batch;
    std::size_t shardCount = 1;
    /// The batch's unit count and fingerprint when submitted (BatchPlan).
    std::size_t unitCount = 0;
    std::string fingerprint;
    FarmSlurmSettings slurm;
    std::vector<FarmSubmission> submissions;

    /// The job as JSON ("format": "versor-farm-job", "version": 1).
    nlohmann::ordered_json toJson() const;
    /// Parses toJson()'s form. Throws FarmInputError naming `origin` and the field for anything
    /// else.
    static FarmJob fromJson(const nlohmann::json& json, const std::string& origin);

    bool operator==(const FarmJob&) const = default;
};

/// The paths inside a farm folder.
struct FarmPaths {
    std::filesystem::path dir;

    std::filesystem::path jobFile() const { return dir / "job.json"; }
    std::filesystem::path script() const { return dir / "job.sbatch"; }
    std::filesystem::path plan() const { return dir / "plan.json"; }
    std::filesystem::path reports() const { return dir / "reports"; }
    std::filesystem::path logs() const { return dir / "logs"; }
};

/// Reads `<dir>/job.json`. Throws FarmInputError when `dir` is not a folder or holds no
/// job.json ("... is not a farm folder"), or the file is not a farm job (naming the file and
/// what is wrong); IoError when it cannot be read.
FarmJob readFarmJob(const std::filesystem::path& dir);

/// Writes `job` to `<dir>/job.json` atomically. Throws IoError.
void writeFarmJob(const std::filesystem::path& dir, const FarmJob& job);

}  // namespace versor
