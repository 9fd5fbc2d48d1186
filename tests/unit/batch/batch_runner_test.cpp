// Planning and running batches: units and fingerprints, input errors found before anything is
// written, a failing scene that does not stop the others, shards that together render every
// frame once, --resume, frames claimed by other workers, and the report's contents.
#include "renderer/batch/batch_runner.h"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <set>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "renderer/batch/batch_error.h"
#include "renderer/core/error.h"
#include "renderer/render/sequence_renderer.h"
#include "renderer/scene/scene_loader.h"
#include "tests/unit/batch/batch_test_support.h"

namespace versor {
namespace {

namespace fs = std::filesystem;
using test::animatedScene;

struct BatchFixture : test::SceneFolder {
    std::vector<BatchJob> jobs(const std::vector<std::string>& paths) {
        std::vector<BatchJob> list;
        for (const std::string& path : paths) list.push_back({path, "command line", {}});
        return list;
    }
    std::size_t claimFiles() const {
        std::size_t count = 0;
        if (!fs::exists(dir.path() / "out")) return 0;
        for (const auto& name : test::TempDir::list(dir.path() / "out")) count += name.ends_with(".claim");
        return count;
    }
};

TEST(BatchPlan, UnitsAreEveryFrameOfEveryScenePlusOnePerFailedScene) {
    BatchFixture f;
    const std::string a = f.write("a.json", animatedScene("a", 4));
    const std::string bad = f.write("bad.json", "{ not json");
    const std::string b = f.write("b.json", animatedScene("b", 3));
    std::vector<BatchJob> jobs = f.jobs({a, bad, b});
    setOverride(jobs[2].overrides, "--frames", "2-3");
    const BatchPlan plan = planBatch(jobs, {});
    ASSERT_EQ(plan.jobs.size(), 3u);
    EXPECT_EQ(plan.units.size(), 4u + 1u + 2u);
    EXPECT_TRUE(plan.jobs[1].failed());
    EXPECT_NE(plan.jobs[1].error.find("bad.json"), std::string::npos) << plan.jobs[1].error;
    EXPECT_EQ(plan.jobs[2].frames, (std::vector<std::int32_t>{2, 3}));
    EXPECT_EQ(plan.jobs[2].outputPaths[0], f.dir.file("out/b.0002.exr"));
    EXPECT_EQ(plan.fingerprint.size(), 16u);

    // The same job gives the same fingerprint; another setting another one; threads do not count.
    EXPECT_EQ(planBatch(jobs, {}).fingerprint, plan.fingerprint);
    SceneOverrides threads, spp;
    threads.threads = 1;
    spp.samplesPerPixel = 2;
    EXPECT_EQ(planBatch(jobs, threads).fingerprint, plan.fingerprint);
    EXPECT_NE(planBatch(jobs, spp).fingerprint, plan.fingerprint);
}

TEST(BatchPlan, OverridesThatDoNotFitAndSharedOutputsAreInputErrors) {
    BatchFixture f;
    const std::string a = f.write("a.json", animatedScene("a", 4));
    const std::string still = f.write("still.json", R"({"camera": {"position": [0, 0, 3]}, "objects": []})");
    const auto messageOf = [&](const std::vector<BatchJob>& jobs, const SceneOverrides& overrides) -> std::string {
        try {
            planBatch(jobs, overrides);
        } catch (const BatchInputError& e) {
            return e.what();
        }
        return "(no error)";
    };
    SceneOverrides frames;
    frames.frames = "1-2";
    EXPECT_EQ(messageOf(f.jobs({still}), frames),
              fmt::format("--frames 1-2: {} has no \"animation\" section, so it has one frame only", still));
    frames.frames = "3-9";
    EXPECT_NE(messageOf(f.jobs({a}), frames).find("frame 5 is outside the animation"), std::string::npos);

    std::vector<BatchJob> twice = f.jobs({a, a});
    twice[1].origin = "jobs.txt:7";
    EXPECT_EQ(messageOf(twice, {}),
              fmt::format("jobs.txt:7: {} frame 1 writes {}, as command line ({} frame 1) does; give the "
                          "jobs different outputs (-o)",
                          a, f.dir.file("out/a.0001.exr"), a));
}

TEST(BatchPlan, AGltfJobIsPlannedWithItsChoicesAndAChoiceTheFileLacksIsAnInputError) {
    const std::string gltf = std::string(VERSOR_SOURCE_DIR) + "/tests/data/gltf/animated.gltf";
    BatchFixture f;
    std::vector<BatchJob> jobs = f.jobs({gltf});
    jobs[0].origin = "jobs.txt:2";
    // Its 2 s animation at 24 frames per second is frames 0-48; at --fps 2, 0-4.
    EXPECT_EQ(planBatch(jobs, {}).jobs[0].frames.size(), 49u);
    setOverride(jobs[0].overrides, "--fps", "2");
    setOverride(jobs[0].overrides, "-o", f.dir.file("out/g.####.exr"));
    const BatchPlan plan = planBatch(jobs, {});
    EXPECT_EQ(plan.jobs[0].frames, (std::vector<std::int32_t>{0, 1, 2, 3, 4}));
    EXPECT_EQ(loadPlannedScene(plan.jobs[0]).animation.lastFrame, 4);

    setOverride(jobs[0].overrides, "--camera", "side");
    try {
        planBatch(jobs, {});
        ADD_FAILURE() << "a camera the file lacks was planned";
    } catch (const BatchInputError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "jobs.txt:2: --camera side: " + gltf + " has no camera of that name or index; it has none");
    }
}

TEST(BatchRunner, TheReportRecordsWhatBecameOfTheTemporalPass) {
    BatchFixture f;
    std::vector<BatchJob> jobs =
        f.jobs({f.write("a.json", animatedScene("a", 3)), f.write("b.json", animatedScene("b", 2))});
    setOverride(jobs[0].overrides, "--denoise", "temporal");
    setOverride(jobs[0].overrides, "--spp", "4");

    // One worker renders all: it runs a's pass over frames 1-3; b has none.
    BatchOptions options;
    options.reportPath = f.dir.file("report.json");
    BatchReport report = runBatch(planBatch(jobs, {}), options);
    ASSERT_EQ(report.scenes.size(), 2u);
    ASSERT_TRUE(report.scenes[0].temporalDenoise);
    const TemporalPassRecord& pass = *report.scenes[0].temporalDenoise;
    EXPECT_EQ(pass, (TemporalPassRecord{TemporalPassStatus::Done, "1-3", 3, pass.seconds}));
    EXPECT_GT(pass.seconds, 0.0);
    EXPECT_FALSE(report.scenes[1].temporalDenoise);
    const nlohmann::json onDisk = nlohmann::json::parse(std::ifstream(options.reportPath));
    EXPECT_EQ(onDisk["scenes"][0]["temporal_denoise"]["status"], "done");
    EXPECT_EQ(onDisk["scenes"][0]["temporal_denoise"]["frames"], "1-3");
    EXPECT_EQ(onDisk["scenes"][0]["temporal_denoise"]["denoised"], 3);
    EXPECT_TRUE(onDisk["scenes"][1]["temporal_denoise"].is_null());

    // Two shards of a alone: the first renders part of its frames and leaves the pass to the
    // worker of the last ones, which finds all three on disk and runs it.
    fs::remove_all(f.dir.path() / "out");
    const BatchPlan plan = planBatch({jobs[0]}, {});
    options.shard = {0, 2};
    report = runBatch(plan, options);
    EXPECT_EQ(*report.scenes[0].temporalDenoise, (TemporalPassRecord{TemporalPassStatus::LeftToOther, "1-3", 0, 0}));
    options.shard = {1, 2};
    report = runBatch(plan, options);
    EXPECT_EQ(report.scenes[0].temporalDenoise->status, TemporalPassStatus::Done);
    EXPECT_EQ(report.scenes[0].temporalDenoise->denoised, 3u);
}

TEST(BatchRunner, AFailingSceneDoesNotStopTheOthersAndTheReportSaysWhat) {
    BatchFixture f;
    const std::string a = f.write("a.json", animatedScene("a", 3));
    const std::string bad = f.write("bad.json", "{ not json");
    const std::string b = f.write("b.json", animatedScene("b", 2));
    const BatchPlan plan = planBatch(f.jobs({a, bad, b}), {});
    BatchOptions options;
    options.reportPath = f.dir.file("report.json");
    const BatchReport report = runBatch(plan, options);

    const ReportTotals totals = report.totals();
    EXPECT_EQ(totals.rendered, 5u);
    EXPECT_EQ(totals.failed, 1u);
    EXPECT_EQ(report.state, "finished");
    for (const char* name : {"a.0001.exr", "a.0002.exr", "a.0003.exr", "b.0001.exr", "b.0002.exr"})
        EXPECT_TRUE(fs::exists(f.dir.path() / "out" / name)) << name;
    EXPECT_EQ(f.claimFiles(), 0u);

    std::ifstream file(options.reportPath);
    const nlohmann::json json = nlohmann::json::parse(file);
    EXPECT_EQ(json["format"], "versor-batch-report");
    EXPECT_EQ(json["state"], "finished");
    EXPECT_EQ(json["job"]["fingerprint"], plan.fingerprint);
    EXPECT_EQ(json["job"]["units"], 6);
    EXPECT_EQ(json["shard"]["index"], 0);
    EXPECT_EQ(json["shard"]["count"], 1);
    EXPECT_EQ(json["totals"]["rendered"], 5);
    ASSERT_EQ(json["scenes"].size(), 3u);
    EXPECT_EQ(json["scenes"][1]["path"], bad);
    EXPECT_EQ(json["scenes"][1]["status"], "failed");
    EXPECT_NE(json["scenes"][1]["error"].get<std::string>().find("bad.json"), std::string::npos);
    EXPECT_EQ(json["scenes"][1]["units"], nlohmann::json::array({3, 4}));
    const nlohmann::json& frame = json["scenes"][0]["frames"][1];
    EXPECT_EQ(frame["unit"], 1);
    EXPECT_EQ(frame["frame"], 2);
    EXPECT_EQ(frame["status"], "rendered");
    EXPECT_EQ(frame["output"], f.dir.file("out/a.0002.exr"));
    EXPECT_GT(frame["seconds"].get<double>(), 0.0);
    EXPECT_GT(frame["samples_per_second"].get<double>(), 0.0);
    EXPECT_TRUE(frame["error"].is_null());
    EXPECT_EQ(json, nlohmann::json::parse(report.toJson().dump())) << "the file is the final report";
}

TEST(BatchRunner, ShardsTogetherRenderEveryFrameOnceAndResumeSkipsThem) {
    BatchFixture f;
    const BatchPlan plan =
        planBatch(f.jobs({f.write("a.json", animatedScene("a", 4)), f.write("b.json", animatedScene("b", 3))}), {});
    std::size_t rendered = 0;
    std::set<std::size_t> units;
    for (std::size_t i = 0; i < 3; ++i) {
        BatchOptions options;
        options.shard = {i, 3};
        const BatchReport report = runBatch(plan, options);
        EXPECT_EQ(report.units, shardUnits(7, {i, 3}));
        rendered += report.totals().rendered;
        for (const SceneRecord& scene : report.scenes)
            for (const FrameRecord& frame : scene.frames) EXPECT_TRUE(units.insert(frame.unit).second) << frame.unit;
    }
    EXPECT_EQ(rendered, 7u);
    EXPECT_EQ(units.size(), 7u);

    BatchOptions resume;
    resume.resume = true;
    const BatchReport again = runBatch(plan, resume);
    EXPECT_EQ(again.totals().completeSkipped, 7u);
    EXPECT_EQ(again.totals().rendered, 0u);
}

TEST(BatchRunner, AFrameAnotherWorkerHoldsOrFinishedIsNotRendered) {
    BatchFixture f;
    const std::string a = f.write("a.json", animatedScene("a", 3));
    const BatchPlan plan = planBatch(f.jobs({a}), {});
    // Frame 1 is held by a live worker elsewhere; frame 3 is finished by another worker while
    // this one renders frame 2.
    fs::create_directories(f.dir.path() / "out");
    std::ofstream(claimPath(f.dir.path() / "out/a.0001.exr", 1))
        << R"({"host": "elsewhere", "pid": 7, "started": "now"})";
    BatchCallbacks callbacks;
    callbacks.frameStarted = [&](const SceneRecord&, const FrameRecord& frame, std::size_t, std::size_t) {
        if (frame.frame != 2) return;
        SequenceOptions other;
        other.frames = {3};
        renderSequence(loadScene(a), other);
    };
    const BatchReport report = runBatch(plan, {}, callbacks);
    const std::vector<FrameRecord>& frames = report.scenes.at(0).frames;
    EXPECT_EQ(frames[0].status, FrameRecordStatus::ClaimedByOther);
    EXPECT_EQ(frames[0].note, "claimed by elsewhere pid 7 since now");
    EXPECT_FALSE(fs::exists(f.dir.path() / "out/a.0001.exr"));
    EXPECT_EQ(frames[1].status, FrameRecordStatus::Rendered);
    EXPECT_EQ(frames[2].status, FrameRecordStatus::CompleteSkipped);
    EXPECT_EQ(frames[2].note, "completed by another worker");
    EXPECT_EQ(f.claimFiles(), 1u) << "only the other worker's claim is left";
}

TEST(BatchRunner, AFrameWhoseWriteFailsWithACommitInFlightGetsTheError) {
    BatchFixture f;
    const BatchPlan plan = planBatch(f.jobs({f.write("a.json", animatedScene("a", 3))}), {});
    // A folder where frame 2's file goes, made once the paths were checked up front: its write
    // is refused while frame 1's commit is in flight.
    BatchCallbacks callbacks;
    callbacks.frameStarted = [&](const SceneRecord&, const FrameRecord& frame, std::size_t, std::size_t) {
        if (frame.frame == 2) fs::create_directories(f.dir.path() / "out/a.0002.exr/in-the-way");
    };
    BatchOptions options;
    options.reportPath = f.dir.file("report.json");
    const BatchReport report = runBatch(plan, options, callbacks);
    const std::vector<FrameRecord>& frames = report.scenes.at(0).frames;
    EXPECT_EQ(frames[0].status, FrameRecordStatus::Rendered);
    EXPECT_EQ(frames[1].status, FrameRecordStatus::Failed);
    EXPECT_NE(frames[1].error.find("a.0002.exr"), std::string::npos) << frames[1].error;
    EXPECT_EQ(frames[2].status, FrameRecordStatus::Failed);
    EXPECT_EQ(frames[2].error, "not rendered: frame 2 of the scene failed");
    EXPECT_FALSE(fs::exists(f.dir.path() / "out/a.0003.exr"));
    EXPECT_EQ(test::TempDir::list(f.dir.path() / "out"), (std::set<std::string>{"a.0001.exr", "a.0002.exr"}))
        << "no claim or temporary file is left";
}

TEST(BatchRunner, CancelLeavesNoClaimAndMarksTheRestInterrupted) {
    BatchFixture f;
    const BatchPlan plan =
        planBatch(f.jobs({f.write("a.json", animatedScene("a", 3)), f.write("b.json", animatedScene("b", 2))}), {});
    std::atomic<bool> cancel{false};
    BatchOptions options;
    options.cancel = &cancel;
    options.reportPath = f.dir.file("report.json");
    BatchCallbacks callbacks;
    // Cancelled as frame 3 starts: frame 3 is abandoned, frame 2 (committing while frame 3
    // started) is still written and reported.
    callbacks.frameStarted = [&](const SceneRecord&, const FrameRecord& frame, std::size_t, std::size_t) {
        if (frame.frame == 3) cancel = true;
    };
    const BatchReport report = runBatch(plan, options, callbacks);
    EXPECT_EQ(report.state, "interrupted");
    EXPECT_EQ(report.scenes[0].frames[1].status, FrameRecordStatus::Rendered);
    EXPECT_TRUE(fs::exists(f.dir.path() / "out/a.0002.exr"));
    EXPECT_FALSE(fs::exists(f.dir.path() / "out/a.0003.exr"));
    EXPECT_EQ(report.totals().rendered, 2u);
    EXPECT_EQ(report.totals().interrupted, 3u);
    EXPECT_EQ(report.scenes[1].status, SceneRecordStatus::Interrupted);
    EXPECT_EQ(f.claimFiles(), 0u);
    std::ifstream file(options.reportPath);
    EXPECT_EQ(nlohmann::json::parse(file)["state"], "interrupted");
}

// The frame statuses of the report on disk, once `done` holds for them (rewrites land from a
// background thread), or as they are after 5 s.
std::vector<std::string> reportStatusesOnDisk(const std::string& path,
                                              const std::function<bool(const std::vector<std::string>&)>& done) {
    std::vector<std::string> statuses;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    do {
        statuses.clear();
        std::ifstream file(path);
        const nlohmann::json json = nlohmann::json::parse(file, nullptr, false);
        if (json.is_object())
            for (const nlohmann::json& frame : json["scenes"][0]["frames"])
                statuses.push_back(frame["status"].get<std::string>());
        if (!statuses.empty() && done(statuses)) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    } while (std::chrono::steady_clock::now() < deadline);
    return statuses;
}

// The report on disk follows every frame, however fast they come: once frame 3 of 3 is
// reported, and before the run's last rewrite (which runBatch makes after this callback
// returns), a rewrite that says all three are rendered lands.
TEST(BatchRunner, TheReportOnDiskFollowsEveryFrame) {
    BatchFixture f;
    const BatchPlan plan = planBatch(f.jobs({f.write("a.json", animatedScene("a", 3))}), {});
    BatchOptions options;
    options.reportPath = f.dir.file("report.json");
    const std::vector<std::string> all{"rendered", "rendered", "rendered"};
    std::vector<std::string> statuses;
    BatchCallbacks callbacks;
    callbacks.frameFinished = [&](const SceneRecord&, const FrameRecord&, std::size_t index, std::size_t) {
        if (index == 2)
            statuses = reportStatusesOnDisk(options.reportPath, [&](const auto& now) { return now == all; });
    };
    runBatch(plan, options, callbacks);
    EXPECT_EQ(statuses, all);
    std::ifstream file(options.reportPath);
    EXPECT_EQ(nlohmann::json::parse(file)["totals"]["rendered"], 3) << "the final report is always written";
}

TEST(BatchRunner, AnOutputFolderThatCannotBeCreatedIsFoundBeforeAnythingRuns) {
    BatchFixture f;
    std::ofstream(f.dir.path() / "blocker") << "a file where a folder should be";
    const std::string scene = f.write("a.json", animatedScene("a", 2));
    std::vector<BatchJob> jobs = f.jobs({scene});
    jobs[0].overrides.output = f.dir.file("blocker/out/a.####.exr");
    const BatchPlan plan = planBatch(jobs, {});
    EXPECT_THROW(checkOutputsWritable(plan, {}, f.dir.file("report.json")), IoError);
    EXPECT_THROW(checkOutputsWritable(planBatch(f.jobs({scene}), {}), {}, f.dir.file("blocker/report.json")), IoError);
    EXPECT_NO_THROW(checkOutputsWritable(planBatch(f.jobs({scene}), {}), {}, f.dir.file("new/report.json")));
    EXPECT_FALSE(fs::exists(f.dir.path() / "new")) << "the check creates nothing";
}

}  // namespace
}  // namespace versor
