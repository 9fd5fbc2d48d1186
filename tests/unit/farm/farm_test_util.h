// Shared by the farm's unit tests: the message of an error, and a
// batch plan and task attempts made by hand, without scene files, so that the farm's state and
// merge can be checked on any layout of units and reports.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "renderer/batch/batch_plan.h"
#include "renderer/batch/batch_report.h"
#include "renderer/core/error.h"
#include "renderer/farm/task_attempt.h"

namespace versor::farm_test {

/// What the versor::Error that `f` throws says; "(no error)" when it throws none.
inline std::string messageOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

/// A plan of scenes with `frameCounts[i]` frames each (frames 1..n, outputs out/s<i>.<frame>.exr);
/// a count of 0 is a scene that fails to load (one unit).
inline BatchPlan makePlan(const std::vector<int>& frameCounts, const std::string& fingerprint = "00aa11bb22cc33dd") {
    BatchPlan plan;
    plan.fingerprint = fingerprint;
    for (std::size_t j = 0; j < frameCounts.size(); ++j) {
        PlannedJob job;
        job.job.scenePath = "s" + std::to_string(j) + ".json";
        job.job.origin = "command line";
        if (frameCounts[j] == 0) {
            job.error = "s" + std::to_string(j) + ".json:1:1: error: broken";
            plan.units.push_back({j, 0});
        }
        for (int f = 1; f <= frameCounts[j]; ++f) {
            job.frames.push_back(f);
            job.outputPaths.push_back("out/s" + std::to_string(j) + "." + std::to_string(f) + ".exr");
            plan.units.push_back({j, static_cast<std::size_t>(f - 1)});
        }
        job.animated = true;
        plan.jobs.push_back(std::move(job));
    }
    return plan;
}

/// The attempt `name` of `shard` of `plan`, every frame with `status`, its report in `state`.
inline TaskAttempt makeAttempt(const BatchPlan& plan, ShardSpec shard, const std::string& name,
                               FrameRecordStatus status, const std::string& state = "finished",
                               const std::string& started = "2026-01-01T00:00:00Z") {
    TaskAttempt attempt;
    attempt.name = name;
    attempt.path = "reports/" + name + ".json";
    attempt.report = makeBatchReport(plan, shard);
    attempt.report.started = started;
    attempt.report.state = state;
    for (SceneRecord& scene : attempt.report.scenes) {
        if (plan.jobs[scene.job].failed()) {
            scene.status = SceneRecordStatus::Failed;
            scene.error = plan.jobs[scene.job].error;
        }
        for (FrameRecord& frame : scene.frames) {
            frame.status = status;
            if (status == FrameRecordStatus::Rendered) frame.seconds = 0.5;
        }
    }
    return attempt;
}

}  // namespace versor::farm_test
