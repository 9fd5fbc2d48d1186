#include "renderer/batch/batch_report.h"

#include <unistd.h>

#include "renderer/batch/frame_claim.h"
#include "renderer/core/json_output.h"
#include "renderer/core/version.h"
#include "renderer/image/atomic_file.h"

namespace versor {

namespace {

nlohmann::ordered_json textOrNull(const std::string& text) {
    return text.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(text);
}

nlohmann::ordered_json rangeJson(const UnitRange& range) {
    return nlohmann::ordered_json::array({range.begin, range.end});
}

nlohmann::ordered_json frameJson(const FrameRecord& frame) {
    return {{"unit", frame.unit},
            {"frame", frame.frame},
            {"status", frameRecordStatusName(frame.status)},
            {"seconds", frame.seconds},
            {"samples_per_second", frame.samplesPerSecond},
            {"output", frame.output},
            {"error", textOrNull(frame.error)},
            {"note", textOrNull(frame.note)}};
}

nlohmann::ordered_json temporalPassJson(const std::optional<TemporalPassRecord>& pass) {
    if (!pass) return nullptr;
    return {{"status", temporalPassStatusName(pass->status)},
            {"frames", pass->frames},
            {"denoised", pass->denoised},
            {"seconds", pass->seconds}};
}

nlohmann::ordered_json sceneJson(const SceneRecord& scene) {
    nlohmann::ordered_json frames = nlohmann::ordered_json::array();
    for (const FrameRecord& frame : scene.frames) frames.push_back(frameJson(frame));
    return {{"job", scene.job},
            {"path", scene.path},
            {"origin", scene.origin},
            {"overrides", scene.overrides},
            {"units", rangeJson(scene.units)},
            {"status", sceneRecordStatusName(scene.status)},
            {"error", textOrNull(scene.error)},
            {"seconds", scene.seconds},
            {"temporal_denoise", temporalPassJson(scene.temporalDenoise)},
            {"frames", std::move(frames)}};
}

}  // namespace

const char* frameRecordStatusName(FrameRecordStatus status) {
    switch (status) {
        case FrameRecordStatus::Pending: return "pending";
        case FrameRecordStatus::Rendered: return "rendered";
        case FrameRecordStatus::CompleteSkipped: return "complete-skipped";
        case FrameRecordStatus::ClaimedByOther: return "claimed-by-other";
        case FrameRecordStatus::Failed: return "failed";
        case FrameRecordStatus::Interrupted: return "interrupted";
    }
    return "unknown";
}

const char* sceneRecordStatusName(SceneRecordStatus status) {
    switch (status) {
        case SceneRecordStatus::Pending: return "pending";
        case SceneRecordStatus::Rendering: return "rendering";
        case SceneRecordStatus::Done: return "done";
        case SceneRecordStatus::Failed: return "failed";
        case SceneRecordStatus::Interrupted: return "interrupted";
    }
    return "unknown";
}

const char* temporalPassStatusName(TemporalPassStatus status) {
    switch (status) {
        case TemporalPassStatus::Pending: return "pending";
        case TemporalPassStatus::Done: return "done";
        case TemporalPassStatus::LeftToOther: return "left-to-other";
        case TemporalPassStatus::Interrupted: return "interrupted";
        case TemporalPassStatus::Failed: return "failed";
    }
    return "unknown";
}

ReportTotals BatchReport::totals() const {
    ReportTotals totals;
    for (const SceneRecord& scene : scenes) {
        if (scene.frames.empty() && scene.status == SceneRecordStatus::Failed) ++totals.failed;
        for (const FrameRecord& frame : scene.frames) {
            switch (frame.status) {
                case FrameRecordStatus::Pending: ++totals.pending; break;
                case FrameRecordStatus::Rendered: ++totals.rendered; break;
                case FrameRecordStatus::CompleteSkipped: ++totals.completeSkipped; break;
                case FrameRecordStatus::ClaimedByOther: ++totals.claimedByOther; break;
                case FrameRecordStatus::Failed: ++totals.failed; break;
                case FrameRecordStatus::Interrupted: ++totals.interrupted; break;
            }
        }
    }
    return totals;
}

nlohmann::ordered_json BatchReport::toJson() const {
    const ReportTotals t = totals();
    nlohmann::ordered_json sceneList = nlohmann::ordered_json::array();
    for (const SceneRecord& scene : scenes) sceneList.push_back(sceneJson(scene));
    return {{"format", "versor-batch-report"},
            {"version", 1},
            {"versor", kVersion},
            {"state", state},
            {"job", {{"fingerprint", fingerprint}, {"jobs", jobCount}, {"units", unitCount}}},
            {"shard", {{"index", shard.index}, {"count", shard.count}, {"units", rangeJson(units)}}},
            {"worker", {{"host", host}, {"pid", pid}, {"started", started}, {"finished", textOrNull(finished)}}},
            {"totals",
             {{"rendered", t.rendered},
              {"complete-skipped", t.completeSkipped},
              {"claimed-by-other", t.claimedByOther},
              {"failed", t.failed},
              {"interrupted", t.interrupted},
              {"pending", t.pending}}},
            {"scenes", std::move(sceneList)}};
}

void BatchReport::write(const std::string& path) const {
    const std::string text = dumpJson(toJson(), 2) + "\n";
    AtomicFile file(path);
    file.write(text.data(), text.size());
    file.commit();
}

SceneRecord sceneRecordAt(const BatchPlan& plan, std::size_t unit) {
    const std::size_t index = plan.units[unit].job;
    const BatchJob& job = plan.jobs[index].job;
    SceneRecord scene;
    scene.job = index;
    scene.path = job.scenePath;
    scene.origin = job.origin;
    scene.overrides = job.overrides.toString();
    scene.units = {unit, unit};
    return scene;
}

BatchReport makeBatchReport(const BatchPlan& plan, ShardSpec shard) {
    BatchReport report;
    report.fingerprint = plan.fingerprint;
    report.jobCount = plan.jobs.size();
    report.unitCount = plan.units.size();
    report.shard = shard;
    report.units = shardUnits(plan.units.size(), shard);
    const ClaimHolder self = currentClaimHolder();
    report.host = self.host;
    report.pid = self.pid;
    report.started = utcTimestamp();
    for (std::size_t u = report.units.begin; u < report.units.end; ++u) {
        const BatchUnit& unit = plan.units[u];
        if (report.scenes.empty() || report.scenes.back().job != unit.job)
            report.scenes.push_back(sceneRecordAt(plan, u));
        SceneRecord& scene = report.scenes.back();
        scene.units.end = u + 1;
        const PlannedJob& job = plan.jobs[unit.job];
        if (job.failed()) continue;
        FrameRecord frame;
        frame.unit = u;
        frame.frame = job.frames[unit.frameIndex];
        frame.output = job.outputPaths[unit.frameIndex];
        scene.frames.push_back(std::move(frame));
    }
    return report;
}

}  // namespace versor
