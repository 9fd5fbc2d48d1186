// The array job script of a farm job (job.sbatch) and the --array lists it is submitted with.
// Each array task runs one shard of the batch: `versor batch --shard <task id>/<shard count>
// --resume` in the job's folder, with its report under reports/ named after the task attempt.
//
// The shard COUNT is written into the script, not taken from ${SLURM_ARRAY_TASK_COUNT}: a
// recovery resubmits only some indices (--array=1,3), and then Slurm's task count is that
// submission's (2), not the job's shard count (4), which would shift every shard.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "renderer/farm/farm_job.h"

namespace versor {

/// `text` quoted for bash: unchanged when it holds only characters no shell treats specially
/// (letters, digits, and `@%+=:,./_-`), otherwise in single quotes with each ' written '\''.
std::string shellQuote(std::string_view text);

/// Ascending distinct `indices` in sbatch's --array form, runs of consecutive ones as ranges:
/// {0,1,2,3} is "0-3", {1,3} "1,3", {0,1,2,5,7,8} "0-2,5,7-8". Asserts a non-empty input.
std::string formatArrayIndices(const std::vector<std::size_t>& indices);

/// The --array value: formatArrayIndices(indices), then "%K" when `maxRunning` is set.
std::string arraySpec(const std::vector<std::size_t>& indices, const std::optional<std::size_t>& maxRunning);

/// The report path a task attempt writes, as a shell word: `<farm>/reports/"${attempt}.json"`,
/// where the script sets attempt=${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID} (a task that
/// Slurm requeued adds `.r<restart count>`, so it never overwrites its first run's record).
std::string reportPathPattern(const std::filesystem::path& farmDir);

/// The script of `job`, whose folder is `farmDir` (absolute). Bash; #SBATCH lines for the
/// job name, logs (logs/%A_%a.out and .err), partition, time limit and extra sbatch arguments;
/// then `cd <workdir>` and `exec <versor> batch ... --plan <farmDir>/plan.json --shard
/// ${SLURM_ARRAY_TASK_ID}/<count> --resume --report <reportPathPattern>`. The array itself is given on the sbatch
/// command line, since the first submission and each recovery have their own.
std::string makeJobScript(const FarmJob& job, const std::filesystem::path& farmDir);

}  // namespace versor
