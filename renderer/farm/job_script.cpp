#include "renderer/farm/job_script.h"

#include <cassert>

#include <fmt/format.h>

namespace versor {

namespace {

bool isShellSafe(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
           std::string_view("@%+=:,./_-").find(c) != std::string_view::npos;
}

}  // namespace

std::string shellQuote(std::string_view text) {
    bool safe = !text.empty();
    for (char c : text) safe = safe && isShellSafe(c);
    if (safe) return std::string(text);
    std::string quoted = "'";
    for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
}

std::string formatArrayIndices(const std::vector<std::size_t>& indices) {
    assert(!indices.empty());
    std::string text;
    for (std::size_t i = 0; i < indices.size();) {
        std::size_t end = i + 1;
        while (end < indices.size() && indices[end] == indices[end - 1] + 1) ++end;
        if (!text.empty()) text += ',';
        text += end - i == 1 ? fmt::format("{}", indices[i]) : fmt::format("{}-{}", indices[i], indices[end - 1]);
        i = end;
    }
    return text;
}

std::string arraySpec(const std::vector<std::size_t>& indices, const std::optional<std::size_t>& maxRunning) {
    std::string spec = formatArrayIndices(indices);
    if (maxRunning) spec += fmt::format("%{}", *maxRunning);
    return spec;
}

std::string reportPathPattern(const std::filesystem::path& farmDir) {
    return shellQuote((farmDir / "reports").string() + "/") + "\"${attempt}.json\"";
}

std::string makeJobScript(const FarmJob& job, const std::filesystem::path& farmDir) {
    const std::filesystem::path logs = farmDir / "logs";
    std::string script = "#!/bin/bash\n";
    script += fmt::format("# Versor farm job \"{}\": batch {} ({} frames) in {} shards, one array task per shard.\n",
                          job.name, job.fingerprint, job.unitCount, job.shardCount);
    script +=
        "# Written by `versor farm submit`; `versor farm recover` resubmits it for the shards that are\n"
        "# not complete, with only their indices in --array (given on the sbatch command line).\n";
    script += fmt::format(
        "# The shard count ({}) is written here on purpose: a recovery submits only some indices\n"
        "# (--array=1,3), and then SLURM_ARRAY_TASK_COUNT is that submission's task count, not the\n"
        "# job's shard count, and the shards would shift.\n",
        job.shardCount);
    script += fmt::format("#SBATCH --job-name={}\n", shellQuote("versor-" + job.name));
    script += fmt::format("#SBATCH --output={}\n", (logs / "%A_%a.out").string());
    script += fmt::format("#SBATCH --error={}\n", (logs / "%A_%a.err").string());
    if (job.slurm.partition) script += fmt::format("#SBATCH --partition={}\n", *job.slurm.partition);
    if (job.slurm.timeLimit) script += fmt::format("#SBATCH --time={}\n", *job.slurm.timeLimit);
    for (const std::string& argument : job.slurm.extraArguments) script += fmt::format("#SBATCH {}\n", argument);
    script += "set -euo pipefail\n";
    script += ": \"${SLURM_ARRAY_TASK_ID:?this script is an sbatch array job: run it with versor farm}\"\n";
    script += "# One report per task attempt, so that a retry never overwrites the first attempt's record.\n";
    script += "attempt=${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}\n";
    script += "if [[ \"${SLURM_RESTART_COUNT:-0}\" != 0 ]]; then attempt+=.r$SLURM_RESTART_COUNT; fi\n";
    script += fmt::format("cd {}\n", shellQuote(job.workdir));
    // exec: scancel's SIGTERM reaches versor itself, which stops without leaving a partial frame.
    script += fmt::format("exec {} batch", shellQuote(job.versor));
    for (const std::string& argument : job.batch.toArguments()) {
        script += ' ';
        script += shellQuote(argument);
    }
    // --plan: the batch as planned at submission, so that no task loads every scene to plan it;
    // the arguments above are still given, for the task to check the job list against the plan.
    script +=
        fmt::format(" \\\n    --plan {} --shard \"${{SLURM_ARRAY_TASK_ID}}/{}\" --resume --quiet \\\n    --report {}\n",
                    shellQuote((farmDir / "plan.json").string()), job.shardCount, reportPathPattern(farmDir));
    return script;
}

}  // namespace versor
