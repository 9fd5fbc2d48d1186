#include "renderer/farm/farm_state.h"

#include <cassert>

#include <fmt/format.h>

#include "renderer/core/plural.h"
#include "renderer/render/sequence_renderer.h"
#include "renderer/sequence/frame_list.h"

namespace versor {

namespace {

// Why a report cannot be counted for this job; empty when it can.
std::string mismatch(const BatchPlan& plan, std::size_t shardCount, const TaskAttempt& attempt) {
    const BatchReport& r = attempt.report;
    if (r.fingerprint != plan.fingerprint)
        return fmt::format("{}: left out: it is of batch {}, not {} (the scenes or job list changed since?)",
                           attempt.path.string(), r.fingerprint, plan.fingerprint);
    if (r.shard.count != shardCount || r.unitCount != plan.units.size())
        return fmt::format("{}: left out: it is shard {} of {} units, this job has {} shards of {} units",
                           attempt.path.string(), r.shard.toString(), r.unitCount, shardCount, plan.units.size());
    const UnitRange expected = shardUnits(plan.units.size(), r.shard);
    for (const SceneRecord& scene : r.scenes) {
        bool inside = scene.units.begin >= expected.begin && scene.units.end <= expected.end;
        for (const FrameRecord& frame : scene.frames) inside = inside && expected.contains(frame.unit);
        if (!inside)
            return fmt::format("{}: left out: it names units outside shard {} (units {}-{})", attempt.path.string(),
                               r.shard.toString(), expected.begin, expected.end);
    }
    return {};
}

void recordAttempt(const TaskAttempt& attempt, std::vector<UnitState>& units) {
    for (const SceneRecord& scene : attempt.report.scenes) {
        if (scene.frames.empty() && scene.status == SceneRecordStatus::Failed) {
            for (std::size_t u = scene.units.begin; u < scene.units.end; ++u) {
                units[u].lastStatus = FrameRecordStatus::Failed;
                units[u].lastAttempt = attempt.name;
                units[u].error = scene.error;
            }
        }
        for (const FrameRecord& frame : scene.frames) {
            UnitState& unit = units[frame.unit];
            unit.lastStatus = frame.status;
            unit.lastAttempt = attempt.name;
            unit.error = frame.error;
            if (frame.status == FrameRecordStatus::Rendered) unit.renderedBy.push_back(attempt.name);
        }
    }
}

ShardStatus judgeShard(const ShardState& shard, const std::vector<UnitState>& units, bool queued) {
    if (shard.missing.empty()) return ShardStatus::Complete;
    if (queued) return ShardStatus::Queued;
    if (shard.attempts.empty()) return ShardStatus::NeverRan;
    for (std::size_t u : shard.missing)
        if (units[u].lastStatus == FrameRecordStatus::Failed) return ShardStatus::Failed;
    return ShardStatus::Incomplete;
}

}  // namespace

const char* shardStatusName(ShardStatus status) {
    switch (status) {
        case ShardStatus::Complete: return "complete";
        case ShardStatus::Queued: return "queued";
        case ShardStatus::Failed: return "failed";
        case ShardStatus::Incomplete: return "incomplete";
        case ShardStatus::NeverRan: return "never ran";
    }
    return "unknown";
}

bool FarmState::complete() const {
    for (const ShardState& shard : shards)
        if (shard.status != ShardStatus::Complete) return false;
    return true;
}

std::vector<std::size_t> FarmState::shardsToRecover() const {
    std::vector<std::size_t> indices;
    for (const ShardState& shard : shards)
        if (shard.status != ShardStatus::Complete && shard.status != ShardStatus::Queued)
            indices.push_back(shard.index);
    return indices;
}

std::vector<std::size_t> FarmState::renderedTwice() const {
    std::vector<std::size_t> result;
    for (std::size_t u = 0; u < units.size(); ++u)
        if (units[u].renderedBy.size() > 1) result.push_back(u);
    return result;
}

std::string describeUnits(const BatchPlan& plan, const std::vector<std::size_t>& units) {
    std::string text;
    for (std::size_t i = 0; i < units.size();) {
        const std::size_t job = plan.units[units[i]].job;
        std::vector<std::int32_t> frames;
        for (; i < units.size() && plan.units[units[i]].job == job; ++i)
            if (!plan.jobs[job].failed()) frames.push_back(plan.jobs[job].frames[plan.units[units[i]].frameIndex]);
        if (!text.empty()) text += ", ";
        const PlannedJob& planned = plan.jobs[job];
        text += planned.failed() ? planned.job.scenePath + " (fails to load)"
                                 : fmt::format("{} {} {}", planned.job.scenePath, nounFor(frames.size(), "frame"),
                                               formatFrameList(frames));
    }
    return text;
}

std::filesystem::path resolveIn(const std::filesystem::path& workdir, const std::string& path) {
    const std::filesystem::path p(path);
    return p.is_absolute() ? p : workdir / p;
}

std::vector<bool> completeUnitsOnDisk(const BatchPlan& plan, const std::filesystem::path& workdir) {
    std::vector<bool> complete(plan.units.size(), false);
    std::vector<std::optional<Scene>> scenes(plan.jobs.size());
    std::vector<bool> tried(plan.jobs.size(), false);
    for (std::size_t u = 0; u < plan.units.size(); ++u) {
        const BatchUnit& unit = plan.units[u];
        const PlannedJob& job = plan.jobs[unit.job];
        if (job.failed()) continue;
        if (!tried[unit.job]) {
            tried[unit.job] = true;
            try {
                scenes[unit.job].emplace(loadPlannedScene(job));
            } catch (const Error&) {
                // It renders no frame now either; its units stay incomplete.
            }
        }
        if (!scenes[unit.job]) continue;
        const std::int32_t frame = job.frames[unit.frameIndex];
        const std::string path = resolveIn(workdir, job.outputPaths[unit.frameIndex]).string();
        complete[u] = frameAlreadyComplete(*scenes[unit.job], frame, path);
    }
    return complete;
}

FarmState computeFarmState(const BatchPlan& plan, std::size_t shardCount, const std::vector<bool>& completeOnDisk,
                           const std::vector<TaskAttempt>& attempts, const std::set<std::size_t>& queuedShards) {
    assert(completeOnDisk.size() == plan.units.size() && shardCount > 0);
    FarmState state;
    state.units.resize(plan.units.size());
    for (std::size_t i = 0; i < shardCount; ++i) {
        ShardState shard;
        shard.index = i;
        shard.units = shardUnits(plan.units.size(), {i, shardCount});
        for (std::size_t u = shard.units.begin; u < shard.units.end; ++u) {
            state.units[u].shard = i;
            state.units[u].complete = completeOnDisk[u];
        }
        state.shards.push_back(std::move(shard));
    }
    for (const TaskAttempt& attempt : attempts) {
        if (std::string why = mismatch(plan, shardCount, attempt); !why.empty()) {
            state.notes.push_back(std::move(why));
            continue;
        }
        ShardState& shard = state.shards[attempt.report.shard.index];
        shard.attempts.push_back(attempt.name);
        shard.lastState = attempt.report.state;
        recordAttempt(attempt, state.units);
    }
    for (ShardState& shard : state.shards) {
        for (std::size_t u = shard.units.begin; u < shard.units.end; ++u)
            if (!state.units[u].complete) shard.missing.push_back(u);
        shard.status = judgeShard(shard, state.units, queuedShards.count(shard.index) > 0);
    }
    return state;
}

}  // namespace versor
