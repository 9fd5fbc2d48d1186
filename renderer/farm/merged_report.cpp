#include "renderer/farm/merged_report.h"

#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "renderer/core/duration_text.h"

namespace versor {

namespace {

struct FoundRecord {
    std::string attempt;
    FrameRecord frame;
    /// Whether the attempt's report never got past "running".
    bool killed = false;
};

// A scene's temporal pass as one attempt recorded it.
struct FoundPass {
    std::string attempt;
    TemporalPassRecord pass;
};

// The first rendering record and the latest record of every unit, by unit.
struct UnitRecords {
    std::map<std::size_t, FoundRecord> firstRender, latest;
    std::map<std::size_t, double> sceneSeconds;  // by job
    // The first attempt that ran the temporal pass, and the latest record of it, by job.
    std::map<std::size_t, FoundPass> passDone, passLatest;
};

UnitRecords collectRecords(const FarmState& state, const std::vector<TaskAttempt>& attempts) {
    UnitRecords records;
    for (const TaskAttempt& attempt : attempts) {
        const auto& names = state.shards.at(attempt.report.shard.index).attempts;
        if (std::find(names.begin(), names.end(), attempt.name) == names.end()) continue;  // left out
        for (const SceneRecord& scene : attempt.report.scenes) {
            records.sceneSeconds[scene.job] += scene.seconds;
            if (scene.temporalDenoise) {
                records.passLatest[scene.job] = {attempt.name, *scene.temporalDenoise};
                if (scene.temporalDenoise->status == TemporalPassStatus::Done)
                    records.passDone.emplace(scene.job, FoundPass{attempt.name, *scene.temporalDenoise});
            }
            for (const FrameRecord& frame : scene.frames) {
                records.latest[frame.unit] = {attempt.name, frame, attempt.report.state == "running"};
                if (frame.status == FrameRecordStatus::Rendered)
                    records.firstRender.emplace(frame.unit, FoundRecord{attempt.name, frame, false});
            }
        }
    }
    return records;
}

FrameRecord finalFrame(std::size_t u, const PlannedJob& job, const BatchUnit& unit, const UnitState& state,
                       const UnitRecords& records) {
    FrameRecord frame;
    frame.unit = u;
    frame.frame = job.frames[unit.frameIndex];
    frame.output = job.outputPaths[unit.frameIndex];
    const auto rendered = records.firstRender.find(u);
    const auto latest = records.latest.find(u);
    if (state.complete) {
        if (rendered != records.firstRender.end()) {
            frame = rendered->second.frame;
            frame.output = job.outputPaths[unit.frameIndex];
        } else {
            frame.status = FrameRecordStatus::CompleteSkipped;
            frame.note =
                latest != records.latest.end() ? latest->second.frame.note : "complete on disk; no attempt ran it";
        }
        return frame;
    }
    if (latest == records.latest.end()) return frame;  // pending: never ran
    const FrameRecord& last = latest->second.frame;
    frame.status = last.status;
    frame.error = last.error;
    frame.note = last.note;
    if (last.status == FrameRecordStatus::Rendered || last.status == FrameRecordStatus::CompleteSkipped) {
        frame.status = FrameRecordStatus::Pending;
        frame.note = fmt::format("{} says {}, but the file is missing or not complete now", latest->second.attempt,
                                 frameRecordStatusName(last.status));
    } else if (last.status == FrameRecordStatus::Pending && latest->second.killed) {
        frame.note = fmt::format("{} stopped before it finished (killed, or still running)", latest->second.attempt);
    }
    return frame;
}

// The pass of job `job` over the whole farm job: done by the first attempt that ran it, else as
// the latest attempt that recorded it says, where left-to-other is pending (no attempt has run it).
std::optional<FoundPass> mergedPass(std::size_t job, const UnitRecords& records) {
    if (const auto done = records.passDone.find(job); done != records.passDone.end()) return done->second;
    const auto latest = records.passLatest.find(job);
    if (latest == records.passLatest.end()) return std::nullopt;
    FoundPass pass = latest->second;
    if (pass.pass.status == TemporalPassStatus::LeftToOther) pass.pass.status = TemporalPassStatus::Pending;
    return pass;
}

SceneRecordStatus sceneStatus(const SceneRecord& scene, const PlannedJob& job, const FarmState& state) {
    if (job.failed()) return SceneRecordStatus::Failed;
    bool done = true, ran = false;
    for (const FrameRecord& frame : scene.frames) {
        if (frame.status == FrameRecordStatus::Failed) return SceneRecordStatus::Failed;
        done = done && state.units[frame.unit].complete;
        ran = ran || !state.units[frame.unit].lastAttempt.empty();
    }
    return done ? SceneRecordStatus::Done : ran ? SceneRecordStatus::Interrupted : SceneRecordStatus::Pending;
}

// What became of a scene's temporal pass, for the table and the page: "s0.json frames 1-4
// denoised again with their neighbours by 41_1 in 1.5 s", or "s0.json frames 1-4: pending, no
// attempt has run it".
std::string describePass(const SceneRecord& scene, const std::map<std::size_t, std::string>& ranBy) {
    const TemporalPassRecord& pass = *scene.temporalDenoise;
    const std::string frames = fmt::format("{} frames {}", scene.path, pass.frames);
    switch (pass.status) {
        case TemporalPassStatus::Done:
            return fmt::format("{} denoised again with their neighbours by {} in {}", frames, ranBy.at(scene.job),
                               formatSeconds(pass.seconds));
        case TemporalPassStatus::Pending: return frames + ": pending, no attempt has run it";
        default:
            return fmt::format("{}: {} after {} of them", frames, temporalPassStatusName(pass.status), pass.denoised);
    }
}

std::string htmlEscape(std::string_view text) {
    std::string out;
    for (char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out += c;
        }
    }
    return out;
}

}  // namespace

MergedReport mergeFarmReport(const FarmJob& job, const std::filesystem::path& farmDir, const BatchPlan& plan,
                             const FarmState& state, std::vector<TaskAttempt> attempts) {
    MergedReport merged;
    merged.state = state;
    merged.job = job;
    merged.farmDir = farmDir;
    merged.plan = plan;
    BatchReport& batch = merged.batch;
    batch.fingerprint = plan.fingerprint;
    batch.jobCount = plan.jobs.size();
    batch.unitCount = plan.units.size();
    batch.shard = {0, 1};
    batch.units = {0, plan.units.size()};
    for (const TaskAttempt& attempt : attempts) {
        if (batch.started.empty() || attempt.report.started < batch.started) batch.started = attempt.report.started;
        batch.finished = std::max(batch.finished, attempt.report.finished);
    }
    batch.state = state.complete() ? "finished" : "incomplete";
    const UnitRecords records = collectRecords(state, attempts);
    for (std::size_t u = 0; u < plan.units.size(); ++u) {
        const BatchUnit& unit = plan.units[u];
        const PlannedJob& job = plan.jobs[unit.job];
        if (batch.scenes.empty() || batch.scenes.back().job != unit.job) {
            SceneRecord scene = sceneRecordAt(plan, u);
            scene.error = job.error;
            const auto seconds = records.sceneSeconds.find(unit.job);
            scene.seconds = seconds == records.sceneSeconds.end() ? 0 : seconds->second;
            if (const std::optional<FoundPass> pass = mergedPass(unit.job, records)) {
                scene.temporalDenoise = pass->pass;
                if (pass->pass.status == TemporalPassStatus::Done)
                    merged.temporalPassAttempts[unit.job] = pass->attempt;
            }
            batch.scenes.push_back(std::move(scene));
        }
        SceneRecord& scene = batch.scenes.back();
        scene.units.end = u + 1;
        if (job.failed()) continue;
        scene.frames.push_back(finalFrame(u, job, unit, state.units[u], records));
    }
    for (SceneRecord& scene : batch.scenes) scene.status = sceneStatus(scene, plan.jobs[scene.job], state);
    merged.attempts = std::move(attempts);
    return merged;
}

nlohmann::ordered_json MergedReport::toJson() const {
    nlohmann::ordered_json json = batch.toJson();
    for (auto& scene : json["scenes"]) {
        if (!scene["temporal_denoise"].is_null()) {
            const auto ran = temporalPassAttempts.find(scene["job"].get<std::size_t>());
            scene["temporal_denoise"]["attempt"] = ran == temporalPassAttempts.end()
                                                       ? nlohmann::ordered_json(nullptr)
                                                       : nlohmann::ordered_json(ran->second);
        }
        for (auto& frame : scene["frames"]) {
            const UnitState& unit = state.units.at(frame["unit"].get<std::size_t>());
            frame["attempt"] = unit.complete && !unit.renderedBy.empty()
                                   ? nlohmann::ordered_json(unit.renderedBy.front())
                                   : nlohmann::ordered_json(nullptr);
            frame["rendered_by"] = unit.renderedBy;
        }
    }
    nlohmann::ordered_json submissions = nlohmann::ordered_json::array();
    // A named copy: a range-for over a member of the temporary job.toJson() would read it after
    // its destruction (found by AddressSanitizer, heap-use-after-free).
    nlohmann::ordered_json jobJson = job.toJson();
    for (const auto& s : jobJson["submissions"]) submissions.push_back(s);
    nlohmann::ordered_json attemptList = nlohmann::ordered_json::array();
    for (const TaskAttempt& a : attempts)
        attemptList.push_back({{"name", a.name},
                               {"shard", a.report.shard.index},
                               {"state", a.report.state},
                               {"host", a.report.host},
                               {"started", a.report.started},
                               {"finished", a.report.finished.empty() ? nlohmann::ordered_json(nullptr)
                                                                      : nlohmann::ordered_json(a.report.finished)},
                               {"report", a.path.string()}});
    nlohmann::ordered_json shardList = nlohmann::ordered_json::array();
    std::size_t complete = 0;
    for (const UnitState& unit : state.units) complete += unit.complete;
    for (const ShardState& s : state.shards)
        shardList.push_back({{"index", s.index},
                             {"status", shardStatusName(s.status)},
                             {"attempts", s.attempts},
                             {"missing", s.missing}});
    json["farm"] = {{"dir", farmDir.string()},
                    {"shards", job.shardCount},
                    {"complete", complete},
                    {"units", state.units.size()},
                    {"submissions", std::move(submissions)},
                    {"attempts", std::move(attemptList)},
                    {"shard_states", std::move(shardList)},
                    {"rendered_twice", state.renderedTwice()},
                    {"notes", state.notes}};
    return json;
}

std::string MergedReport::table() const {
    std::size_t width = 5;
    for (const SceneRecord& scene : batch.scenes) width = std::max(width, scene.path.size());
    const auto row = [&](std::string_view name, auto frames, auto rendered, auto skipped, auto missing, auto failed,
                         std::string_view time, std::string_view status) {
        return fmt::format("{:<{}}  {:>6}  {:>8}  {:>7}  {:>7}  {:>6}  {:>11}  {}\n", name, width, frames, rendered,
                           skipped, missing, failed, time, status);
    };
    std::string text = row("scene", "frames", "rendered", "skipped", "missing", "failed", "time", "status");
    std::size_t totals[5] = {};
    double seconds = 0;
    for (const SceneRecord& scene : batch.scenes) {
        std::size_t counts[5] = {scene.frames.size(), 0, 0, 0, 0};
        for (const FrameRecord& frame : scene.frames) {
            counts[1] += frame.status == FrameRecordStatus::Rendered;
            counts[2] += frame.status == FrameRecordStatus::CompleteSkipped;
            counts[3] += !state.units[frame.unit].complete;
            counts[4] += frame.status == FrameRecordStatus::Failed;
        }
        if (scene.frames.empty()) counts[0] = counts[3] = counts[4] = 1;
        for (int i = 0; i < 5; ++i) totals[i] += counts[i];
        seconds += scene.seconds;
        text += row(scene.path, counts[0], counts[1], counts[2], counts[3], counts[4], formatSeconds(scene.seconds),
                    sceneRecordStatusName(scene.status));
    }
    text += row("total", totals[0], totals[1], totals[2], totals[3], totals[4], formatSeconds(seconds), batch.state);
    for (const ShardState& shard : state.shards) {
        if (shard.status == ShardStatus::Complete) continue;
        text += fmt::format(
            "shard {}: {}{}: missing {}\n", shard.index, shardStatusName(shard.status),
            shard.attempts.empty() ? "" : fmt::format(" (last attempt {}, {})", shard.attempts.back(), shard.lastState),
            describeUnits(plan, shard.missing));
    }
    for (const SceneRecord& scene : batch.scenes)
        if (scene.temporalDenoise) text += "temporal pass: " + describePass(scene, temporalPassAttempts) + "\n";
    for (std::size_t u : state.renderedTwice()) {
        std::string names;
        for (const std::string& name : state.units[u].renderedBy) names += (names.empty() ? "" : ", ") + name;
        text += fmt::format("rendered twice: {} by {}\n", describeUnits(plan, {u}), names);
    }
    for (const std::string& note : state.notes) text += "note: " + note + "\n";
    return text;
}

std::string MergedReport::html(const std::vector<std::string>& sheets) const {
    const ReportTotals t = batch.totals();
    std::size_t complete = 0;
    for (const UnitState& unit : state.units) complete += unit.complete;
    std::string page = "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\">\n";
    page += fmt::format("<title>versor farm {}</title>\n", htmlEscape(job.name));
    page +=
        "<style>body{font-family:sans-serif}table{border-collapse:collapse}td,th{padding:2px 8px;"
        "border-bottom:1px solid #ddd;text-align:left}.rendered,.complete-skipped{color:#070}"
        ".failed,.pending,.interrupted{color:#a00}.twice{background:#fdd}</style></head><body>\n";
    page += fmt::format(
        "<h1>Farm job {}</h1>\n<p>Batch {}: {} of {} frames complete; {} rendered, {} skipped, {} failed; "
        "{} shards, {} task attempts; state {}.</p>\n",
        htmlEscape(job.name), batch.fingerprint, complete, state.units.size(), t.rendered, t.completeSkipped, t.failed,
        job.shardCount, attempts.size(), batch.state);
    for (std::size_t s = 0; s < batch.scenes.size(); ++s) {
        const SceneRecord& scene = batch.scenes[s];
        page += fmt::format("<h2>{}</h2>\n<p>{}, {}</p>\n", htmlEscape(scene.path), sceneRecordStatusName(scene.status),
                            formatSeconds(scene.seconds));
        if (!scene.error.empty()) page += fmt::format("<p class=\"failed\">{}</p>\n", htmlEscape(scene.error));
        if (scene.temporalDenoise)
            page += fmt::format("<p>Temporal pass: {}</p>\n", htmlEscape(describePass(scene, temporalPassAttempts)));
        if (s < sheets.size() && !sheets[s].empty())
            page += fmt::format("<p><img src=\"{}\" alt=\"contact sheet of {}\"></p>\n", htmlEscape(sheets[s]),
                                htmlEscape(scene.path));
        if (scene.frames.empty()) continue;
        page +=
            "<table><tr><th>frame</th><th>status</th><th>attempt</th><th>seconds</th><th>output</th><th>note</th></"
            "tr>\n";
        for (const FrameRecord& frame : scene.frames) {
            const UnitState& unit = state.units[frame.unit];
            std::string by;
            for (const std::string& name : unit.renderedBy) by += (by.empty() ? "" : ", ") + name;
            page += fmt::format(
                "<tr{}><td>{}</td><td class=\"{}\">{}</td><td>{}</td><td>{:.2f}</td><td>{}</td><td>{}</td></tr>\n",
                unit.renderedBy.size() > 1 ? " class=\"twice\"" : "", frame.frame, frameRecordStatusName(frame.status),
                frameRecordStatusName(frame.status), htmlEscape(by), frame.seconds, htmlEscape(frame.output),
                htmlEscape(frame.error.empty() ? frame.note : frame.error));
        }
        page += "</table>\n";
    }
    page += "</body></html>\n";
    return page;
}

}  // namespace versor
