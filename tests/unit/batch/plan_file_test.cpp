// The plan file: a plan written and read back is the same plan (and renders the same shards);
// an edited or damaged file, a missing one and a changed job list are refused with messages
// naming the file and the JSON path.
#include "renderer/batch/plan_file.h"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <sstream>

#include <fmt/format.h>

#include "renderer/batch/batch_error.h"
#include "renderer/batch/batch_runner.h"
#include "renderer/core/error.h"
#include "tests/unit/batch/batch_test_support.h"

namespace versor {
namespace {

namespace fs = std::filesystem;
using test::animatedScene;

struct PlanFixture : test::SceneFolder {
    // a.json (4 frames, its own --frames and --seed), a scene that fails to load, b.json (3).
    std::vector<BatchJob> jobs() {
        std::vector<BatchJob> list = {{write("a.json", animatedScene("a", 5)), "jobs.txt:1", {}},
                                      {write("bad.json", "{ not json"), "jobs.txt:2", {}},
                                      {write("b.json", animatedScene("b", 3)), "command line", {}}};
        setOverride(list[0].overrides, "--frames", "2-5");
        setOverride(list[0].overrides, "--seed", "18446744073709551615");
        // A threshold whose shortest decimal text must read back to the same double.
        setOverride(list[0].overrides, "--noise-threshold", "0.0123456789");
        setOverride(list[0].overrides, "--min-spp", "2");
        setOverride(list[0].overrides, "--time-limit", "0.1");
        // The picture and denoising overrides too: a plan that dropped them (as it once did)
        // would not make its own fingerprint.
        setOverride(list[0].overrides, "--view", "standard");
        setOverride(list[0].overrides, "--exposure", "0.5");
        setOverride(list[0].overrides, "--denoise", "temporal");
        return list;
    }
    SceneOverrides commandLine() const {
        SceneOverrides overrides;
        setOverride(overrides, "--spp", "2");
        setOverride(overrides, "--resolution", "6x4");
        setOverride(overrides, "--threads", "1");
        setOverride(overrides, "--max-depth", "3");
        return overrides;
    }
    nlohmann::json json(const BatchPlan& plan) const { return nlohmann::json::parse(planToJson(plan).dump()); }
};

std::string messageOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

void expectSamePlan(const BatchPlan& read, const BatchPlan& planned) {
    EXPECT_EQ(read.fingerprint, planned.fingerprint);
    ASSERT_EQ(read.jobs.size(), planned.jobs.size());
    for (std::size_t j = 0; j < read.jobs.size(); ++j) {
        EXPECT_EQ(read.jobs[j].job.scenePath, planned.jobs[j].job.scenePath);
        EXPECT_EQ(read.jobs[j].job.origin, planned.jobs[j].job.origin);
        EXPECT_EQ(read.jobs[j].job.overrides, planned.jobs[j].job.overrides) << j;
        EXPECT_EQ(read.jobs[j].frames, planned.jobs[j].frames);
        EXPECT_EQ(read.jobs[j].outputPaths, planned.jobs[j].outputPaths);
        EXPECT_EQ(read.jobs[j].animated, planned.jobs[j].animated);
        EXPECT_EQ(read.jobs[j].outputOrigin, planned.jobs[j].outputOrigin);
        EXPECT_EQ(read.jobs[j].error, planned.jobs[j].error);
    }
    ASSERT_EQ(read.units.size(), planned.units.size());
    for (std::size_t u = 0; u < read.units.size(); ++u) {
        EXPECT_EQ(read.units[u].job, planned.units[u].job);
        EXPECT_EQ(read.units[u].frameIndex, planned.units[u].frameIndex);
    }
}

TEST(PlanFile, WrittenAndReadBackIsTheSamePlan) {
    PlanFixture f;
    const BatchPlan planned = planBatch(f.jobs(), f.commandLine());
    ASSERT_TRUE(planned.jobs[1].failed());
    const std::string path = f.dir.file("plan.json");
    writePlanFile(path, planned);
    const BatchPlan read = readPlanFile(path);
    expectSamePlan(read, planned);
    EXPECT_EQ(read.jobs[0].job.overrides.seed, 18446744073709551615ull);
    EXPECT_EQ(read.jobs[0].frames, (std::vector<std::int32_t>{2, 3, 4, 5}));
    EXPECT_EQ(read.units.size(), 4u + 1u + 3u);
}

TEST(PlanFile, AShardOfAReadPlanRendersWhatTheSameShardOfThePlannedOneDoes) {
    PlanFixture f;
    const BatchPlan planned = planBatch(f.jobs(), f.commandLine());
    writePlanFile(f.dir.file("plan.json"), planned);
    const BatchPlan read = readPlanFile(f.dir.file("plan.json"));
    BatchOptions options;
    options.shard = {1, 2};
    const BatchReport report = runBatch(read, options);
    EXPECT_EQ(report.fingerprint, planned.fingerprint);
    EXPECT_EQ(report.units, shardUnits(planned.units.size(), {1, 2}));
    // Units 4-7: the scene that fails (one failed unit) and b.json's 3 frames; none of a.json.
    EXPECT_EQ(report.totals().rendered, 3u);
    EXPECT_EQ(report.totals().failed, 1u);
    EXPECT_TRUE(fs::exists(f.dir.path() / "out" / "b.0001.exr"));
    EXPECT_TRUE(fs::exists(f.dir.path() / "out" / "b.0003.exr"));
    EXPECT_FALSE(fs::exists(f.dir.path() / "out" / "a.0005.exr"));
}

TEST(PlanFile, AnEditedPlanWhoseFingerprintIsNotItsJobsIsRefused) {
    PlanFixture f;
    const BatchPlan planned = planBatch(f.jobs(), f.commandLine());
    nlohmann::json json = f.json(planned);
    json["jobs"][2]["overrides"][0][1] = "64";  // --spp 2 -> 64
    const std::string message = messageOf([&] { planFromJson(json, "farm/x/plan.json"); });
    EXPECT_NE(message.find("farm/x/plan.json: fingerprint: "), std::string::npos) << message;
    EXPECT_NE(message.find(planned.fingerprint), std::string::npos) << message;
    EXPECT_NE(message.find("edited or damaged"), std::string::npos) << message;

    json = f.json(planned);
    json["jobs"][0]["frames"] = {2, 3, 4, 6};
    EXPECT_THROW(planFromJson(json, "plan.json"), BatchInputError);

    json = f.json(planned);
    json["units"] = 9;
    EXPECT_NE(messageOf([&] {
                  planFromJson(json, "plan.json");
              }).find("plan.json: units: expected the jobs' unit count, 8, found 9"),
              std::string::npos);
}

TEST(PlanFile, ABadFieldIsNamedByFileAndJsonPath) {
    PlanFixture f;
    const BatchPlan planned = planBatch(f.jobs(), f.commandLine());
    const auto expectMessage = [&](const std::function<void(nlohmann::json&)>& edit, const std::string& expected) {
        nlohmann::json json = f.json(planned);
        edit(json);
        const std::string message = messageOf([&] { planFromJson(json, "p.json"); });
        EXPECT_NE(message.find(expected), std::string::npos) << message;
    };
    expectMessage([](nlohmann::json& j) { j["jobs"][2]["frames"][1] = "2"; },
                  "p.json: jobs[2].frames[1]: expected a frame number, found \"2\"");
    expectMessage([](nlohmann::json& j) { j["jobs"][0].erase("scene"); },
                  "p.json: jobs[0]: expected a field \"scene\"");
    expectMessage(
        [](nlohmann::json& j) {
            j["jobs"][0]["overrides"][1] = {"--spp", "0"};
        },
        "p.json: jobs[0].overrides[1]: --spp: expected an integer");
    expectMessage(
        [](nlohmann::json& j) {
            j["jobs"][0]["overrides"][0] = {"--bogus", "1"};
        },
        "p.json: jobs[0].overrides[0]: expected an override of versor batch, found \"--bogus\"");
    expectMessage([](nlohmann::json& j) { j["jobs"][2]["outputs"].erase(0); },
                  "p.json: jobs[2].outputs: expected one output per frame (3), found 2");
    expectMessage([](nlohmann::json& j) { j["jobs"][1]["frames"] = {1}; },
                  "p.json: jobs[1].frames: expected no frames");
    expectMessage([](nlohmann::json& j) { j["jobs"][2]["animated"] = 1; },
                  "p.json: jobs[2].animated: expected true or false");
    expectMessage([](nlohmann::json& j) { j["format"] = "versor-farm-job"; },
                  "p.json: format: expected a versor batch plan");
    expectMessage([](nlohmann::json& j) { j["version"] = 2; }, "p.json: version: expected version 1, found 2");
    expectMessage([](nlohmann::json& j) { j["jobs"] = nlohmann::json::array(); },
                  "p.json: jobs: expected at least one job");
}

TEST(PlanFile, AMissingOrUnreadableFileIsNamed) {
    PlanFixture f;
    const std::string missing = f.dir.file("nope.json");
    EXPECT_THROW(readPlanFile(missing), IoError);
    EXPECT_NE(messageOf([&] { readPlanFile(missing); }).find(missing), std::string::npos);
    const std::string broken = f.write("broken.json", "{\"format\": ");
    const std::string message = messageOf([&] { readPlanFile(broken); });
    EXPECT_NE(message.find(broken + ": not a batch plan: not valid JSON"), std::string::npos) << message;
    EXPECT_THROW(readPlanFile(broken), BatchInputError);
}

TEST(PlanFile, AChangedJobListIsRefusedButAnotherThreadCountIsNot) {
    PlanFixture f;
    const std::vector<BatchJob> jobs = f.jobs();
    const BatchPlan plan = planBatch(jobs, f.commandLine());
    EXPECT_NO_THROW(checkPlanMatchesJobs(plan, jobs, f.commandLine(), "plan.json"));
    SceneOverrides otherThreads = f.commandLine();
    otherThreads.threads = 8;
    EXPECT_NO_THROW(checkPlanMatchesJobs(plan, jobs, otherThreads, "plan.json"));

    std::vector<BatchJob> reordered = {jobs[2], jobs[1], jobs[0]};
    EXPECT_NE(messageOf([&] {
                  checkPlanMatchesJobs(plan, reordered, f.commandLine(), "plan.json");
              }).find("plan.json: the batch's job list has changed since this plan was made: job 1 is "),
              std::string::npos);
    std::vector<BatchJob> fewer = {jobs[0], jobs[1]};
    EXPECT_NE(messageOf([&] {
                  checkPlanMatchesJobs(plan, fewer, f.commandLine(), "plan.json");
              }).find("it has 2 jobs now, 3 in the plan"),
              std::string::npos);
    SceneOverrides moreSamples = f.commandLine();
    moreSamples.samplesPerPixel = 4;
    const std::string message = messageOf([&] { checkPlanMatchesJobs(plan, jobs, moreSamples, "plan.json"); });
    EXPECT_NE(message.find("--spp 4"), std::string::npos) << message;
    EXPECT_THROW(checkPlanMatchesJobs(plan, jobs, moreSamples, "plan.json"), BatchInputError);
}

TEST(PlanFile, AScenesChangedFramesAreStillFoundWhenItsTaskLoadsIt) {
    PlanFixture f;
    const BatchPlan planned = planBatch(f.jobs(), f.commandLine());
    writePlanFile(f.dir.file("plan.json"), planned);
    f.write("b.json", animatedScene("b", 2));  // frame 3 is gone
    const BatchPlan read = readPlanFile(f.dir.file("plan.json"));
    EXPECT_NE(messageOf([&] { loadPlannedScene(read.jobs[2]); }).find("changed since the batch started"),
              std::string::npos);
}

}  // namespace
}  // namespace versor
