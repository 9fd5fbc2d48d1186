#include "renderer/batch/batch_runner.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "renderer/batch/report_writer.h"
#include "renderer/core/error.h"
#include "renderer/core/exception_message.h"
#include "renderer/core/seconds_since.h"
#include "renderer/render/sequence_renderer.h"
#include "renderer/sequence/frame_list.h"
#include "renderer/sequence/frame_resume.h"

namespace versor {

namespace fs = std::filesystem;

namespace {

// What a frame's file is, to tell whether another worker wrote it since the batch started (the
// atomic writer renames a new file into place: a new inode, a new modification time).
struct FileIdentity {
    bool exists = false;
    dev_t device = 0;
    ino_t inode = 0;
    std::int64_t mtimeSeconds = 0, mtimeNanoseconds = 0;
    off_t size = 0;

    bool operator==(const FileIdentity&) const = default;
};

FileIdentity identityOf(const std::string& path) {
    struct stat info {};
    if (::stat(path.c_str(), &info) != 0) return {};
    return {true, info.st_dev, info.st_ino, info.st_mtim.tv_sec, info.st_mtim.tv_nsec, info.st_size};
}

fs::path folderOf(const std::string& path) {
    const fs::path parent = fs::path(path).parent_path();
    return parent.empty() ? fs::path(".") : parent;
}

// `basis` says what a relative path was resolved against (outputPathBasis()).
void checkFolderWritable(const fs::path& folder, const std::string& basis) {
    // The nearest part of the path that exists must be a folder we may create entries in.
    fs::path existing = folder;
    std::error_code error;
    while (!fs::exists(existing, error)) {
        const fs::path parent = existing.parent_path();
        existing = parent.empty() || parent == existing ? fs::path(".") : parent;
        if (existing == ".") break;
    }
    if (!fs::is_directory(existing, error))
        throw IoError(folder.string(), fmt::format("cannot create this output folder: {} is not a folder ({})",
                                                   existing.string(), basis));
    if (::access(existing.c_str(), W_OK | X_OK) != 0)
        throw IoError(folder.string(),
                      fmt::format("cannot write in {}: {} ({})", existing.string(), std::strerror(errno), basis));
}

std::string staleReason(const ClaimFile& claim) {
    return claim.state == ClaimState::StaleDeadProcess ? "its process is gone"
                                                       : "not refreshed within the claim timeout";
}

// The state shared by every scene of one run.
struct Run {
    const BatchPlan& plan;
    const BatchOptions& options;
    const BatchCallbacks& callbacks;
    BatchReport report;
    std::size_t frameCount = 0;  // frames of the shard, for progress
    std::size_t framesBefore = 0;
    std::map<std::size_t, FileIdentity> baseline;  // unit -> its file when the batch started

    // The report's rewrites (report_writer.h), none without a report path. The report is
    // rewritten after every change: the run's start and end, a failure, every frame finished
    // (rendered, skipped or left to another worker), a scene done. In the background, coalesced,
    // so the render never waits for the disk, and a killed worker's report misses at most the
    // frames finished during its last rewrite (milliseconds), not a second's worth or more. A
    // report never says more than the disk holds: a frame is marked rendered only once its
    // file is committed. `versor farm status` takes the farm's state from the disk.
    std::unique_ptr<ReportWriter> writer;

    // Asks for a rewrite; with `wait`, returns once it is on disk. Throws the IoError of a
    // rewrite that failed.
    void save(bool wait = false) {
        if (!writer) return;
        writer->request(report);
        if (wait) writer->wait();
    }
    bool cancelled() const { return options.cancel && options.cancel->load(); }
};

// Marks the frames of `scene` from `first` on that have no final status.
void finishRemaining(SceneRecord& scene, std::size_t first, FrameRecordStatus status, const std::string& error) {
    for (std::size_t i = first; i < scene.frames.size(); ++i) {
        FrameRecord& frame = scene.frames[i];
        if (frame.status != FrameRecordStatus::Pending) continue;
        frame.status = status;
        frame.error = error;
    }
}

// Claims a frame about to render; see BatchOptions::resume for the check after winning.
ClaimDecision claimFrame(Run& run, FrameRecord& record, const std::string& path, const std::string& key,
                         std::unique_ptr<FrameClaim>& held) {
    ClaimAttempt attempt = FrameClaim::acquire(path, run.options.claims);
    if (!attempt.claim) {
        record.note = "claimed by " + attempt.holder.describe();
        return ClaimDecision::LeftToOther;
    }
    held = std::move(attempt.claim);
    if (!attempt.takenOver.empty()) {
        const ClaimFile& stale = attempt.takenOver.back();
        record.note = fmt::format("took over the claim of {} ({})", stale.holder.describe(), staleReason(stale));
    }
    // Another worker may have finished the frame just before this one claimed it.
    if (inspectExistingFrame(path, key).isComplete() &&
        (run.options.resume || identityOf(path) != run.baseline[record.unit])) {
        held.reset();
        record.note = "completed by another worker";
        return ClaimDecision::AlreadyComplete;
    }
    return ClaimDecision::Render;
}

void recordOutcome(FrameRecord& record, const FrameOutcome& outcome) {
    if (outcome.skipped) {
        record.status = FrameRecordStatus::CompleteSkipped;
    } else if (outcome.leftToOther) {
        record.status = FrameRecordStatus::ClaimedByOther;
    } else {
        record.status = FrameRecordStatus::Rendered;
        record.seconds = outcome.statistics.renderSeconds;
        const double seconds = outcome.statistics.renderSeconds > 0 ? outcome.statistics.renderSeconds : 1e-9;
        record.samplesPerSecond = double(outcome.statistics.samples) / seconds;
    }
}

// One scene of the shard, rendered by one renderSequence call (so its world is built once).
class SceneRun {
public:
    SceneRun(Run& run, SceneRecord& scene) : m_run(run), m_scene(scene), m_job(run.plan.jobs[scene.job]) {}

    // Renders the shard's frames of the scene; returns false when cancelled.
    bool render() {
        if (m_job.failed()) {
            fail(m_job.error, 0);
            return true;
        }
        m_scene.status = SceneRecordStatus::Rendering;
        SequenceOptions sequence;
        for (const FrameRecord& frame : m_scene.frames) sequence.frames.push_back(frame.frame);
        sequence.temporalFrames = m_job.frames;
        sequence.resume = m_run.options.resume;
        sequence.outputOrigin = m_job.outputOrigin;
        sequence.outputBasis = outputPathBasis(m_job);
        // Small frames would otherwise wait on the disk for each frame's fsyncs (a good part of
        // a farm task's time, benchmarks/README.md); a frame is still reported rendered only
        // once it is on disk, and its claim held until then.
        sequence.overlapFrameWrites = true;
        // A temporary untouched for a claim's lifetime is a dead worker's, as a claim is.
        sequence.staleTemporaryAge = m_run.options.claims.timeout;
        try {
            const Scene loaded = loadPlannedScene(m_job);
            if (loaded.output.denoise == DenoiseMode::Temporal) {
                m_scene.temporalDenoise = TemporalPassRecord{};
                m_scene.temporalDenoise->frames = formatFrameList(m_job.frames);
                m_run.save();
            }
            const SequenceResult result = renderSequence(loaded, sequence, callbacks());
            m_held.clear();
            m_scene.seconds = secondsSince(m_start);
            if (result.cancelled) {
                finishRemaining(m_scene, 0, FrameRecordStatus::Interrupted, "");
                m_scene.status = SceneRecordStatus::Interrupted;
                finishTemporalPass(TemporalPassStatus::Interrupted);
                m_run.save();
                return false;
            }
            m_scene.status = SceneRecordStatus::Done;
            finishTemporalPass(result.temporalPassLeftToOther ? TemporalPassStatus::LeftToOther
                                                              : TemporalPassStatus::Done);
            m_run.save();
            if (loaded.output.denoise == DenoiseMode::Temporal && m_run.callbacks.sequenceDenoised)
                m_run.callbacks.sequenceDenoised(m_scene, result.denoisedAgain, result.temporalPassLeftToOther);
        } catch (const std::exception& e) {
            // Any exception, not only versor::Error, is this scene's failure: the others render.
            m_held.clear();
            // From the first frame without a final status: frames finish in order, and with
            // overlapped writes the one that failed may be the frame before m_current (its
            // commit failed while m_current rendered).
            finishTemporalPass(TemporalPassStatus::Failed);
            fail(describeException(e), 0);
        }
        return true;
    }

private:
    SequenceCallbacks callbacks() {
        SequenceCallbacks callbacks;
        callbacks.cancel = m_run.options.cancel;
        callbacks.tileProgress = m_run.callbacks.tileProgress;
        callbacks.frameStarted = [this](std::int32_t, std::size_t index, std::size_t) {
            m_current = index;
            if (m_run.callbacks.frameStarted)
                m_run.callbacks.frameStarted(m_scene, m_scene.frames[index], m_run.framesBefore + index,
                                             m_run.frameCount);
        };
        callbacks.claim = [this](std::int32_t, const std::string& path, const std::string& key) {
            return claimFrame(m_run, m_scene.frames[m_current], path, key, m_held[m_current]);
        };
        callbacks.frameFinished = [this](const FrameOutcome& outcome, std::size_t index, std::size_t) {
            frameFinished(outcome, index);
        };
        // Only a temporal scene's sequence runs the pass, and its record was set when it loaded.
        callbacks.frameDenoisedAgain = [this](const std::string&, std::size_t, std::size_t, double seconds) {
            ++m_scene.temporalDenoise->denoised;
            m_scene.temporalDenoise->seconds += seconds;
            m_run.save();
        };
        return callbacks;
    }

    // The temporal pass's status once the sequence has ended (or failed), for a scene that has one.
    void finishTemporalPass(TemporalPassStatus status) {
        if (m_scene.temporalDenoise) m_scene.temporalDenoise->status = status;
    }

    void frameFinished(const FrameOutcome& outcome, std::size_t index) {
        FrameRecord& record = m_scene.frames[index];
        recordOutcome(record, outcome);
        const auto held = m_held.find(index);
        std::unique_ptr<FrameClaim> claim = held == m_held.end() ? nullptr : std::move(held->second);
        if (held != m_held.end()) m_held.erase(held);
        if (claim && record.status == FrameRecordStatus::Rendered && claim->supersededByOther())
            record.note += (record.note.empty() ? "" : "; ") +
                           std::string(
                               "another worker took this frame's claim over while it rendered (this worker "
                               "stalled for longer than the claim timeout)");
        claim.reset();  // the frame is written: release its claim
        m_run.save();
        if (m_run.callbacks.frameFinished)
            m_run.callbacks.frameFinished(m_scene, record, m_run.framesBefore + index, m_run.frameCount);
    }

    // The first frame from `first` on without a final status gets the error, the later ones
    // say why they were not rendered.
    void fail(const std::string& error, std::size_t first) {
        m_scene.status = SceneRecordStatus::Failed;
        m_scene.error = error;
        std::optional<std::int32_t> failedFrame;
        for (std::size_t i = first; i < m_scene.frames.size(); ++i) {
            FrameRecord& frame = m_scene.frames[i];
            if (frame.status != FrameRecordStatus::Pending) continue;
            frame.status = FrameRecordStatus::Failed;
            frame.error = failedFrame ? fmt::format("not rendered: frame {} of the scene failed", *failedFrame) : error;
            if (!failedFrame) failedFrame = frame.frame;
        }
        m_scene.seconds = secondsSince(m_start);
        m_run.save();
        if (m_run.callbacks.sceneFailed) m_run.callbacks.sceneFailed(m_scene);
    }

    Run& m_run;
    SceneRecord& m_scene;
    const PlannedJob& m_job;
    const std::chrono::steady_clock::time_point m_start = std::chrono::steady_clock::now();
    // The claims held, by frame index: the frame rendering and the one before it while its
    // file is committed.
    std::map<std::size_t, std::unique_ptr<FrameClaim>> m_held;
    std::size_t m_current = 0;  // index of the frame being worked on
};

}  // namespace

void checkOutputsWritable(const BatchPlan& plan, ShardSpec shard, const std::string& reportPath) {
    std::map<fs::path, std::string> folders;  // each folder, with the basis of the first path in it
    const UnitRange range = shardUnits(plan.units.size(), shard);
    for (std::size_t u = range.begin; u < range.end; ++u) {
        const PlannedJob& job = plan.jobs[plan.units[u].job];
        if (!job.failed())
            folders.try_emplace(folderOf(job.outputPaths[plan.units[u].frameIndex]), outputPathBasis(job));
    }
    if (!reportPath.empty()) folders.try_emplace(folderOf(reportPath), "the report, relative to the current folder");
    for (const auto& [folder, basis] : folders) checkFolderWritable(folder, basis);
}

BatchReport runBatch(const BatchPlan& plan, const BatchOptions& options, const BatchCallbacks& callbacks) {
    Run run{plan, options, callbacks, makeBatchReport(plan, options.shard), 0, 0, {}, {}};
    if (!options.reportPath.empty()) run.writer = std::make_unique<ReportWriter>(options.reportPath);
    for (const SceneRecord& scene : run.report.scenes) {
        run.frameCount += scene.frames.size();
        if (!options.resume)
            for (const FrameRecord& frame : scene.frames) run.baseline[frame.unit] = identityOf(frame.output);
    }
    run.save();
    bool cancelled = false;
    for (SceneRecord& scene : run.report.scenes) {
        if (cancelled || run.cancelled()) {
            cancelled = true;
            scene.status = SceneRecordStatus::Interrupted;
            finishRemaining(scene, 0, FrameRecordStatus::Interrupted, "");
            continue;
        }
        cancelled = !SceneRun(run, scene).render();
        run.framesBefore += scene.frames.size();
    }
    run.report.state = cancelled ? "interrupted" : "finished";
    run.report.finished = utcTimestamp();
    run.save(true);
    return run.report;
}

}  // namespace versor
