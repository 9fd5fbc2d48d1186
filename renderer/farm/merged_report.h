// One report for a whole farm job: every unit of every shard with its final status and the
// task attempt that rendered it, in the batch report's own JSON form (renderer/batch/
// batch_report.h; shard 0 of 1, all units) with a "farm" section added, and as a table and an
// HTML page like a local batch's. A unit that two attempts rendered is flagged: the farm's
// claims and --resume exist so that it never happens.
//
// Additions to the batch report's JSON: every frame has "attempt" (the attempt whose render is
// on disk, or null) and "rendered_by" (every attempt that rendered it); the top level has
//
//     "farm": {"dir": "farm/x", "shards": 4, "complete": 12, "units": 12,
//              "submissions": [{"job_id": "41", "array": "0-3", "kind": "submit", ...}],
//              "attempts": [{"name": "41_0", "shard": 0, "state": "finished", "host": "n1",
//                            "started": "...", "finished": "...", "report": "farm/x/reports/41_0.json"}],
//              "shard_states": [{"index": 0, "status": "complete", "attempts": ["41_0"], "missing": []}],
//              "rendered_twice": [], "notes": []}
//
// and "state" is "finished" when every unit is complete, else "incomplete". A scene's
// "temporal_denoise" (its pass over every frame of the job, run by one of the attempts) is the
// record of the first attempt that ran it, status "done", with "attempt" its name; else the
// latest attempt's record, with "attempt" null and a left-to-other read as pending (no attempt
// has run it yet: every attempt so far left it to the one that renders the last frames, or that
// one has not got there).
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "renderer/batch/batch_plan.h"
#include "renderer/batch/batch_report.h"
#include "renderer/farm/farm_job.h"
#include "renderer/farm/farm_state.h"
#include "renderer/farm/task_attempt.h"

namespace versor {

/// The merged report of a farm job.
struct MergedReport {
    /// Every unit of the job: rendered (by the first attempt that rendered it, with its time),
    /// complete-skipped (on disk but no attempt says it rendered it), or, when not complete,
    /// the latest attempt's status (failed, interrupted, ...) or pending if none ran it.
    BatchReport batch;
    FarmState state;
    /// The attempts, oldest first.
    std::vector<TaskAttempt> attempts;
    FarmJob job;
    BatchPlan plan;
    std::filesystem::path farmDir;
    /// By job: the attempt that ran the scene's temporal pass (its "temporal_denoise" is "done").
    std::map<std::size_t, std::string> temporalPassAttempts;

    /// The batch report's JSON with the farm's additions (file comment).
    nlohmann::ordered_json toJson() const;
    /// A table like `versor batch`'s summary: one line per scene (rendered, skipped, missing,
    /// failed, time, status), the totals, then each shard that is not complete and each frame
    /// rendered twice.
    std::string table() const;
    /// A self-contained HTML page: the totals, one section per scene with a contact sheet (when
    /// `sheets` names one per scene, relative to the page) and a row per frame.
    std::string html(const std::vector<std::string>& sheets = {}) const;
};

/// Merges `attempts` (oldest first) over `state` of `plan` for `job` in `farmDir`.
MergedReport mergeFarmReport(const FarmJob& job, const std::filesystem::path& farmDir, const BatchPlan& plan,
                             const FarmState& state, std::vector<TaskAttempt> attempts);

}  // namespace versor
