// Where a farm job stands, from the frames on disk and the task attempts' reports alone: for
// every unit (a frame of a scene) whether its file is complete and right, which attempts
// rendered it and what the last attempt said; for every shard whether it is complete, failed,
// incomplete, never ran or still queued. `versor farm status` prints it, `recover` resubmits the
// shards that are not complete, `report` merges it into one batch report.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "renderer/batch/batch_plan.h"
#include "renderer/batch/batch_report.h"
#include "renderer/farm/task_attempt.h"

namespace versor {

/// One unit of the job.
struct UnitState {
    std::size_t shard = 0;
    /// Whether its frame file is complete, with the render key the batch would write now
    /// (renderer/sequence/frame_resume.h). Never for a scene that fails to load.
    bool complete = false;
    /// The attempts (TaskAttempt::name) whose reports say they rendered it, oldest first. More
    /// than one means the frame was rendered twice.
    std::vector<std::string> renderedBy;
    /// What the latest attempt that had the unit says of it (none when none ran it).
    std::optional<FrameRecordStatus> lastStatus;
    std::string lastAttempt;
    /// The latest attempt's error for the unit, if it failed.
    std::string error;
};

/// Where one shard stands.
enum class ShardStatus {
    /// Every unit's frame is on disk, complete.
    Complete,
    /// Slurm still has the task queued or running.
    Queued,
    /// A unit failed in the shard's latest attempt (its scene failed to load or render).
    Failed,
    /// It ran (a report exists) but not every frame is complete: cancelled, killed, timed out.
    Incomplete,
    /// No report of it: it never started.
    NeverRan,
};

/// "complete", "queued", "failed", "incomplete", "never ran".
const char* shardStatusName(ShardStatus status);

struct ShardState {
    std::size_t index = 0;
    UnitRange units;
    ShardStatus status = ShardStatus::NeverRan;
    /// Its attempts, oldest first.
    std::vector<std::string> attempts;
    /// The state its latest attempt's report ended in ("finished", "interrupted", or "running"
    /// for a worker killed before it could say), empty when none.
    std::string lastState;
    /// The units whose frames are not complete.
    std::vector<std::size_t> missing;
};

/// The whole job.
struct FarmState {
    std::vector<UnitState> units;
    std::vector<ShardState> shards;
    /// Reports that were left out and why (another job's, another shard count).
    std::vector<std::string> notes;

    /// Whether every shard is complete.
    bool complete() const;
    /// The indices of the shards to resubmit: neither complete nor queued, ascending.
    std::vector<std::size_t> shardsToRecover() const;
    /// The units that more than one attempt rendered.
    std::vector<std::size_t> renderedTwice() const;
};

/// Which of `plan`'s units have a complete frame file with the right render key: each scene
/// is loaded once (loadPlannedScene) to compute its frames' keys; a relative output path is
/// taken relative to `workdir`. A scene that no longer loads has no complete frame.
std::vector<bool> completeUnitsOnDisk(const BatchPlan& plan, const std::filesystem::path& workdir);

/// The state of `plan` split into `shardCount` shards, from the units complete on disk (one
/// flag per unit), the attempts (oldest first, readTaskAttempts()) and the shards Slurm still
/// has queued. A report of another batch (its fingerprint is not plan's) or another shard count,
/// or naming units outside its shard, is left out with a note.
FarmState computeFarmState(const BatchPlan& plan, std::size_t shardCount, const std::vector<bool>& completeOnDisk,
                           const std::vector<TaskAttempt>& attempts, const std::set<std::size_t>& queuedShards);

/// The frames of `units` of `plan` in a few words: "a.json frames 3-4, b.json frames 1"; a
/// scene that fails to load reads "c.json (fails to load)".
std::string describeUnits(const BatchPlan& plan, const std::vector<std::size_t>& units);

/// `path` as seen from `workdir`: unchanged when absolute.
std::filesystem::path resolveIn(const std::filesystem::path& workdir, const std::string& path);

}  // namespace versor
