// Running one shard of a planned batch: each scene of the shard is loaded once (its meshes built
// once for all its frames), each frame claimed before it renders (frame_claim.h) so that
// workers sharing the output folder never render the same frame, and the report rewritten as
// frames finish (batch_report.h). A scene that fails is recorded and the next one renders; Ctrl-C (the cancel
// flag) stops at once, keeping every finished frame and leaving no partial frame or claim.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <functional>
#include <string>

#include "renderer/batch/batch_plan.h"
#include "renderer/batch/batch_report.h"
#include "renderer/batch/frame_claim.h"
#include "renderer/batch/shard.h"

namespace versor {

struct BatchOptions {
    ShardSpec shard;
    /// Skip frames whose file is complete and was written for the same settings (as
    /// `versor render --resume`). Without it a frame that was there before the batch started is
    /// rendered again, but one another worker finished while this batch ran is never.
    bool resume = false;
    ClaimSettings claims;
    /// Where the report is written (at the start, after every frame and at the end); empty for
    /// none. Rewrites during the run land from a background thread, a little after the frames
    /// they report (report_writer.h); the last one is on disk when runBatch returns.
    std::string reportPath;
    /// Set from any thread (e.g. on Ctrl-C) to stop.
    const std::atomic<bool>* cancel = nullptr;
};

/// Progress, for a command line. `index` counts the shard's frames from 0, of `count`.
struct BatchCallbacks {
    /// Before a frame is checked, claimed and rendered.
    std::function<void(const SceneRecord&, const FrameRecord&, std::size_t index, std::size_t count)> frameStarted;
    /// Tiles done and in all, within the frame being rendered.
    std::function<void(int, int)> tileProgress;
    /// After a frame has its final status.
    std::function<void(const SceneRecord&, const FrameRecord&, std::size_t index, std::size_t count)> frameFinished;
    /// After a scene failed (its error is in the record).
    std::function<void(const SceneRecord&)> sceneFailed;
    /// After the frames of a scene denoised with their neighbours ("denoise": "temporal") were
    /// rendered: the pass wrote `frames` again, or (leftToOther) it was left to the worker that
    /// renders the sequence's last frames (renderSequence).
    std::function<void(const SceneRecord&, std::size_t frames, bool leftToOther)> sequenceDenoised;
};

/// Throws IoError for the first folder the shard would write in (every output folder of its
/// units, and the report's) that neither exists as a writable folder nor can be created (a
/// file in the way, no permission). Creates nothing.
void checkOutputsWritable(const BatchPlan& plan, ShardSpec shard, const std::string& reportPath);

/// Renders `options.shard` of `plan`; returns the final report (also written to
/// options.reportPath). Throws IoError only when the report cannot be written; every failure of
/// a scene or a frame is recorded in the report instead.
BatchReport runBatch(const BatchPlan& plan, const BatchOptions& options, const BatchCallbacks& callbacks = {});

}  // namespace versor
