#include "renderer/batch/plan_file.h"

#include <limits>
#include <utility>

#include <fmt/format.h>

#include "renderer/batch/batch_error.h"
#include "renderer/core/error.h"
#include "renderer/core/input_file.h"
#include "renderer/core/json_field_reader.h"
#include "renderer/core/json_output.h"
#include "renderer/core/plural.h"
#include "renderer/core/run_inputs.h"
#include "renderer/image/atomic_file.h"

namespace versor {

namespace {

using PlanReader = JsonFieldReader<BatchInputError>;

// The overrides as [option, value] pairs that setOverride() reads back to the same fields: all
// of them, so that a plan's jobs make the fingerprint it records.
nlohmann::ordered_json overridePairs(const SceneOverrides& o) {
    nlohmann::ordered_json pairs = nlohmann::ordered_json::array();
    for (const auto& [option, value] : o.options()) pairs.push_back({option, value});
    return pairs;
}

SceneOverrides overridesFromJson(const PlanReader& read, const nlohmann::json& job, const std::string& where) {
    SceneOverrides overrides;
    const std::string path = jsonFieldPath(where, "overrides");
    const nlohmann::json& pairs = read.array(job, where, "overrides");
    for (std::size_t i = 0; i < pairs.size(); ++i) {
        const nlohmann::json& pair = pairs[i];
        const std::string at = fmt::format("{}[{}]", path, i);
        if (!pair.is_array() || pair.size() != 2 || !pair[0].is_string() || !pair[1].is_string())
            read.fail(at, fmt::format("expected an [option, value] pair of strings, found {}", dumpJson(pair)));
        bool known = false;
        try {
            known = setOverride(overrides, pair[0].get<std::string>(), pair[1].get<std::string>());
        } catch (const Error& e) {
            read.fail(at, e.what());
        }
        if (!known)
            read.fail(at,
                      fmt::format("expected an override of versor batch, found \"{}\"", pair[0].get<std::string>()));
    }
    return overrides;
}

std::vector<std::int32_t> framesFromJson(const PlanReader& read, const nlohmann::json& job, const std::string& where) {
    const nlohmann::json& list = read.array(job, where, "frames");
    std::vector<std::int32_t> frames;
    frames.reserve(list.size());
    for (std::size_t i = 0; i < list.size(); ++i) {
        const nlohmann::json& value = list[i];
        const bool fits = value.is_number_integer() &&
                          value.get<std::int64_t>() >= std::numeric_limits<std::int32_t>::min() &&
                          value.get<std::int64_t>() <= std::numeric_limits<std::int32_t>::max();
        if (!fits)
            read.fail(fmt::format("{}.frames[{}]", where, i),
                      fmt::format("expected a frame number, found {}", dumpJson(value)));
        frames.push_back(value.get<std::int32_t>());
        if (i > 0 && frames[i] <= frames[i - 1])
            read.fail(fmt::format("{}.frames[{}]", where, i),
                      fmt::format("expected frames in ascending order, found {} after {}", frames[i], frames[i - 1]));
    }
    return frames;
}

PlannedJob jobFromJson(const PlanReader& read, const nlohmann::json& json, const std::string& where) {
    PlannedJob planned;
    planned.job.scenePath = read.text(json, where, "scene");
    planned.job.origin = read.text(json, where, "origin");
    planned.job.overrides = overridesFromJson(read, json, where);
    planned.animated = read.boolean(json, where, "animated");
    planned.outputOrigin = read.text(json, where, "output_origin");
    planned.frames = framesFromJson(read, json, where);
    planned.outputPaths = read.texts(json, where, "outputs");
    planned.error = read.textOrNull(json, where, "error");
    if (planned.failed() && !planned.frames.empty())
        read.fail(jsonFieldPath(where, "frames"),
                  "expected no frames for a scene that failed to load (\"error\" is set)");
    if (!planned.failed() && planned.frames.empty())
        read.fail(jsonFieldPath(where, "frames"), "expected at least one frame, found none");
    if (planned.outputPaths.size() != planned.frames.size())
        read.fail(jsonFieldPath(where, "outputs"), fmt::format("expected one output per frame ({}), found {}",
                                                               planned.frames.size(), planned.outputPaths.size()));
    return planned;
}

std::string describeJob(const BatchJob& job) { return fmt::format("{} ({})", job.scenePath, job.origin); }

SceneOverrides withoutThreads(SceneOverrides overrides) {
    overrides.threads.reset();
    return overrides;
}

}  // namespace

nlohmann::ordered_json planToJson(const BatchPlan& plan) {
    nlohmann::ordered_json jobs = nlohmann::ordered_json::array();
    for (const PlannedJob& planned : plan.jobs)
        jobs.push_back(
            {{"scene", planned.job.scenePath},
             {"origin", planned.job.origin},
             {"overrides", overridePairs(planned.job.overrides)},
             {"animated", planned.animated},
             {"output_origin", planned.outputOrigin},
             {"frames", planned.frames},
             {"outputs", planned.outputPaths},
             {"error", planned.failed() ? nlohmann::ordered_json(planned.error) : nlohmann::ordered_json(nullptr)}});
    return {{"format", "versor-batch-plan"},
            {"version", 1},
            {"fingerprint", plan.fingerprint},
            {"units", plan.units.size()},
            {"jobs", std::move(jobs)}};
}

BatchPlan planFromJson(const nlohmann::json& json, const std::string& origin) {
    const PlanReader read(origin);
    const auto format = json.is_object() ? json.find("format") : json.end();
    if (format == json.end() || *format != "versor-batch-plan")
        read.fail("format", "expected a versor batch plan (\"format\": \"versor-batch-plan\")");
    if (read.count(json, "", "version") != 1)
        read.fail("version", fmt::format("expected version 1, found {}", dumpJson(json["version"])));
    BatchPlan plan;
    const std::string recorded = read.text(json, "", "fingerprint");
    const std::size_t unitCount = read.count(json, "", "units");
    const nlohmann::json& jobs = read.array(json, "", "jobs");
    if (jobs.empty()) read.fail("jobs", "expected at least one job, found none");
    for (std::size_t j = 0; j < jobs.size(); ++j)
        plan.jobs.push_back(jobFromJson(read, jobs[j], fmt::format("jobs[{}]", j)));
    plan.units = planUnits(plan.jobs);
    if (plan.units.size() != unitCount)
        read.fail("units", fmt::format("expected the jobs' unit count, {}, found {}", plan.units.size(), unitCount));
    plan.fingerprint = planFingerprint(plan.jobs);
    if (plan.fingerprint != recorded)
        read.fail("fingerprint",
                  fmt::format("the jobs make batch {}, not the {} recorded: the file was edited or damaged; "
                              "plan the batch again",
                              plan.fingerprint, recorded));
    return plan;
}

void writePlanFile(const std::string& path, const BatchPlan& plan) {
    // Compact: a plan of many frames is read by every task of a farm job.
    const std::string text = dumpJson(planToJson(plan)) + "\n";
    AtomicFile file(path);
    file.write(text.data(), text.size());
    file.commit();
}

BatchPlan readPlanFile(const std::string& path) {
    const std::string text = readInputDocument(path, kMaxJsonInputBytes, "the batch plan");
    registerRunInput(path);
    nlohmann::json json;
    try {
        json = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        throw BatchInputError(fmt::format("{}: not a batch plan: not valid JSON: {}", path, e.what()));
    }
    return planFromJson(json, path);
}

void checkPlanMatchesJobs(const BatchPlan& plan, const std::vector<BatchJob>& jobs, const SceneOverrides& commandLine,
                          const std::string& planPath) {
    const auto changed = [&](const std::string& what) {
        throw BatchInputError(
            fmt::format("{}: the batch's job list has changed since this plan was made: {}; plan the "
                        "batch again (versor batch --write-plan, or a new versor farm submit)",
                        planPath, what));
    };
    for (std::size_t j = 0; j < jobs.size() && j < plan.jobs.size(); ++j) {
        const BatchJob& planned = plan.jobs[j].job;
        if (jobs[j].scenePath != planned.scenePath)
            changed(fmt::format("job {} is {} now, {} in the plan", j + 1, describeJob(jobs[j]), describeJob(planned)));
        const SceneOverrides now = withoutThreads(jobs[j].overrides.over(commandLine));
        if (now != withoutThreads(planned.overrides))
            changed(fmt::format("job {}, {}, has the overrides \"{}\" now, \"{}\" in the plan", j + 1,
                                describeJob(jobs[j]), now.toString(), withoutThreads(planned.overrides).toString()));
    }
    if (jobs.size() != plan.jobs.size())
        changed(fmt::format("it has {} now, {} in the plan", plural(jobs.size(), "job"), plan.jobs.size()));
}

}  // namespace versor
