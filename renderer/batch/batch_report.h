// The batch report: what one worker did with its shard, as JSON, so that a farm tool (issue 6:
// merging shard reports, finding what is missing or failed) can read it without parsing logs.
// It is rewritten atomically when the run starts and ends, after every failure and after every
// frame and scene done (in the background, coalesced: renderer/batch/report_writer.h), so a run
// that is interrupted still leaves a full report and one that is killed a valid report of what
// it did but for the frames finished in its last milliseconds; a killed run's "state" stays
// "running", and the frame it was rendering reads "pending" (the frames on disk say what is
// complete; `versor farm status` reads them).
//
//     {
//       "format": "versor-batch-report", "version": 1, "versor": "0.1.0",
//       "state": "finished",                    // running | finished | interrupted
//       "job": {"fingerprint": "3f2a...", "jobs": 2, "units": 12},
//       "shard": {"index": 0, "count": 3, "units": [0, 4]},       // [begin, end) of the units
//       "worker": {"host": "node17", "pid": 4242, "started": "2024-...Z", "finished": "...Z"},
//       "totals": {"rendered": 3, "complete-skipped": 1, "claimed-by-other": 0, "failed": 0,
//                  "interrupted": 0, "pending": 0},
//       "scenes": [{"job": 0, "path": "a.json", "origin": "jobs.txt:1", "overrides": "--spp 2",
//                   "units": [0, 4], "status": "done", "error": null, "seconds": 0.4,
//                   "temporal_denoise": {"status": "done", "frames": "1-48", "denoised": 48,
//                                        "seconds": 1.9},
//                   "frames": [{"unit": 0, "frame": 1, "status": "rendered", "seconds": 0.02,
//                               "samples_per_second": 51200.0, "output": "out/a.0001.exr",
//                               "error": null, "note": null}, ...]}]
//     }
//
// A scene that failed to load has no frames; its one unit is `units`. Statuses of a frame:
// pending (not finished), rendered, complete-skipped (already there and right),
// claimed-by-other (another worker held its claim), failed, interrupted. Of a scene: pending,
// rendering, done, failed, interrupted.
//
// "temporal_denoise" is what became of the pass that denoises a scene's frames again with their
// neighbours ("denoise": "temporal", --denoise temporal), once every frame of the job is on
// disk; null for a scene not denoised so, and for one not loaded yet. "frames" are the frames
// it covers, every frame of the job over all shards (a frame list as --frames takes it);
// "denoised" how many of them this worker wrote again and "seconds" the time it spent on them.
// Its status: pending (the scene's frames are still rendering), done (this worker denoised
// them all), left-to-other (a frame of the job was not on disk yet when this worker had
// rendered its own, so the worker that renders the last frames runs the pass), interrupted,
// failed (the scene failed, before the pass or in it).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "renderer/batch/batch_plan.h"
#include "renderer/batch/shard.h"
#include "renderer/core/utc_timestamp.h"

namespace versor {

/// What happened to one frame.
enum class FrameRecordStatus { Pending, Rendered, CompleteSkipped, ClaimedByOther, Failed, Interrupted };

/// "pending", "rendered", "complete-skipped", "claimed-by-other", "failed", "interrupted".
const char* frameRecordStatusName(FrameRecordStatus status);

/// What happened to one scene.
enum class SceneRecordStatus { Pending, Rendering, Done, Failed, Interrupted };

/// "pending", "rendering", "done", "failed", "interrupted".
const char* sceneRecordStatusName(SceneRecordStatus status);

struct FrameRecord {
    /// The unit's index in the whole batch.
    std::size_t unit = 0;
    std::int32_t frame = 0;
    FrameRecordStatus status = FrameRecordStatus::Pending;
    /// Render time (0 unless rendered).
    double seconds = 0;
    double samplesPerSecond = 0;
    std::string output;
    std::string error;
    /// Anything else worth knowing: who holds the claim, a stale claim taken over.
    std::string note;
};

/// What became of a scene's temporal denoising pass (file comment).
enum class TemporalPassStatus { Pending, Done, LeftToOther, Interrupted, Failed };

/// "pending", "done", "left-to-other", "interrupted", "failed".
const char* temporalPassStatusName(TemporalPassStatus status);

struct TemporalPassRecord {
    TemporalPassStatus status = TemporalPassStatus::Pending;
    /// Every frame of the job, as a frame list ("1-48").
    std::string frames;
    /// Frames this worker wrote again, and the seconds it spent on them.
    std::size_t denoised = 0;
    double seconds = 0;

    bool operator==(const TemporalPassRecord&) const = default;
};

struct SceneRecord {
    std::size_t job = 0;
    std::string path;
    std::string origin;
    std::string overrides;
    /// The shard's units of this job, [begin, end).
    UnitRange units;
    SceneRecordStatus status = SceneRecordStatus::Pending;
    std::string error;
    /// Wall time spent on the scene: loading, building, rendering, writing.
    double seconds = 0;
    /// Set once the scene is loaded, if it is denoised with its neighbours.
    std::optional<TemporalPassRecord> temporalDenoise;
    std::vector<FrameRecord> frames;
};

/// Frames by status.
struct ReportTotals {
    std::size_t rendered = 0, completeSkipped = 0, claimedByOther = 0, failed = 0, interrupted = 0, pending = 0;
};

struct BatchReport {
    std::string fingerprint;
    std::size_t jobCount = 0;
    std::size_t unitCount = 0;
    ShardSpec shard;
    UnitRange units;
    std::string host;
    std::int64_t pid = 0;
    std::string started;
    std::string finished;
    /// "running", "finished" or "interrupted".
    std::string state = "running";
    std::vector<SceneRecord> scenes;

    /// Frames by status; a failed scene without frames counts as one failed frame.
    ReportTotals totals() const;
    /// The report as JSON (layout in the file comment).
    nlohmann::ordered_json toJson() const;
    /// Writes toJson() to `path` atomically (renderer/image/atomic_file.h). Throws IoError.
    void write(const std::string& path) const;
};

/// The record of the scene of `plan`'s unit `unit`, as the first of its units: job, path, origin
/// and overrides from the plan, units [unit, unit), pending, no frames yet.
SceneRecord sceneRecordAt(const BatchPlan& plan, std::size_t unit);

/// The report of `shard` of `plan` before anything ran: every scene of the shard pending with
/// every one of its frames, each output path filled in. Host, pid and start time are this
/// process's, now.
BatchReport makeBatchReport(const BatchPlan& plan, ShardSpec shard);

}  // namespace versor
