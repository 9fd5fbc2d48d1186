#include "renderer/farm/merged_report.h"

#include <gtest/gtest.h>

#include "tests/unit/farm/farm_test_util.h"

namespace versor {
namespace {

using farm_test::makeAttempt;
using farm_test::makePlan;

FarmJob jobFor(const BatchPlan& plan, std::size_t shards) {
    FarmJob job;
    job.name = "t";
    job.workdir = "/w";
    job.shardCount = shards;
    job.unitCount = plan.units.size();
    job.fingerprint = plan.fingerprint;
    job.submissions = {{"41", "0-1", "submit", "2026-01-01T00:00:00Z"}};
    return job;
}

MergedReport merge(const BatchPlan& plan, std::size_t shards, const std::vector<bool>& disk,
                   const std::vector<TaskAttempt>& attempts) {
    const FarmState state = computeFarmState(plan, shards, disk, attempts, {});
    return mergeFarmReport(jobFor(plan, shards), "/farm/t", plan, state, attempts);
}

TEST(MergedReport, AccountsForEveryUnitWithTheAttemptThatRenderedIt) {
    const BatchPlan plan = makePlan({3, 2});  // shards of 2: [0,2), [2,5)
    std::vector<TaskAttempt> attempts = {
        makeAttempt(plan, {0, 2}, "41_0", FrameRecordStatus::Rendered),
        makeAttempt(plan, {1, 2}, "41_1", FrameRecordStatus::Interrupted, "interrupted"),
        makeAttempt(plan, {1, 2}, "45_1", FrameRecordStatus::Rendered, "finished", "2026-01-01T01:00:00Z")};
    attempts[2].report.scenes[0].frames[0].status = FrameRecordStatus::CompleteSkipped;  // unit 2 was on disk
    const MergedReport merged = merge(plan, 2, std::vector<bool>(5, true), attempts);
    EXPECT_EQ(merged.batch.state, "finished");
    EXPECT_EQ(merged.batch.shard, (ShardSpec{0, 1}));
    EXPECT_EQ(merged.batch.units, (UnitRange{0, 5}));
    const ReportTotals totals = merged.batch.totals();
    EXPECT_EQ(totals.rendered, 4u);
    EXPECT_EQ(totals.completeSkipped, 1u);
    EXPECT_EQ(totals.rendered + totals.completeSkipped, plan.units.size());

    const nlohmann::ordered_json json = merged.toJson();
    EXPECT_EQ(json["format"], "versor-batch-report");
    EXPECT_EQ(json["scenes"][0]["frames"][0]["attempt"], "41_0");
    EXPECT_EQ(json["scenes"][1]["frames"][0]["attempt"], "45_1");
    EXPECT_TRUE(json["scenes"][0]["frames"][2]["attempt"].is_null());  // skipped, rendered by none
    EXPECT_EQ(json["farm"]["complete"], 5);
    EXPECT_EQ(json["farm"]["attempts"].size(), 3u);
    EXPECT_TRUE(json["farm"]["rendered_twice"].empty());
    EXPECT_EQ(json["scenes"][1]["status"], "done");
}

TEST(MergedReport, CarriesTheTemporalPassOfTheAttemptThatRanIt) {
    const BatchPlan plan = makePlan({4, 2});  // shards of 2: [0,3), [3,6): job 0 is in both
    std::vector<TaskAttempt> attempts = {makeAttempt(plan, {0, 2}, "41_0", FrameRecordStatus::Rendered),
                                         makeAttempt(plan, {1, 2}, "41_1", FrameRecordStatus::Rendered)};
    attempts[0].report.scenes[0].temporalDenoise = TemporalPassRecord{TemporalPassStatus::LeftToOther, "1-4", 0, 0};
    attempts[1].report.scenes[0].temporalDenoise = TemporalPassRecord{TemporalPassStatus::Done, "1-4", 4, 1.5};
    nlohmann::ordered_json json = merge(plan, 2, std::vector<bool>(6, true), attempts).toJson();
    EXPECT_EQ(json["scenes"][0]["temporal_denoise"],
              nlohmann::ordered_json(
                  {{"status", "done"}, {"frames", "1-4"}, {"denoised", 4}, {"seconds", 1.5}, {"attempt", "41_1"}}));
    EXPECT_TRUE(json["scenes"][1]["temporal_denoise"].is_null());  // not denoised with its neighbours
    const MergedReport done = merge(plan, 2, std::vector<bool>(6, true), attempts);
    EXPECT_NE(done.table().find("temporal pass: s0.json frames 1-4 denoised again with their neighbours by 41_1 in "
                                "1.5 s\n"),
              std::string::npos)
        << done.table();
    EXPECT_NE(done.html().find("<p>Temporal pass: s0.json frames 1-4 denoised again"), std::string::npos);

    // Only left to another so far: pending, run by none.
    attempts.pop_back();
    const MergedReport pending = merge(plan, 2, {true, true, true, false, false, false}, attempts);
    json = pending.toJson();
    EXPECT_EQ(json["scenes"][0]["temporal_denoise"]["status"], "pending");
    EXPECT_TRUE(json["scenes"][0]["temporal_denoise"]["attempt"].is_null());
    EXPECT_NE(pending.table().find("temporal pass: s0.json frames 1-4: pending, no attempt has run it\n"),
              std::string::npos)
        << pending.table();

    // An attempt that was interrupted in the pass says so until one runs it.
    attempts.push_back(makeAttempt(plan, {1, 2}, "41_1", FrameRecordStatus::Rendered, "interrupted"));
    attempts[1].report.scenes[0].temporalDenoise = TemporalPassRecord{TemporalPassStatus::Interrupted, "1-4", 1, 0.4};
    json = merge(plan, 2, std::vector<bool>(6, true), attempts).toJson();
    EXPECT_EQ(json["scenes"][0]["temporal_denoise"]["status"], "interrupted");
    EXPECT_EQ(json["scenes"][0]["temporal_denoise"]["denoised"], 1);
    EXPECT_NE(merge(plan, 2, std::vector<bool>(6, true), attempts)
                  .table()
                  .find("temporal pass: s0.json frames 1-4: interrupted after 1 of them\n"),
              std::string::npos);
}

TEST(MergedReport, FlagsDoubleRendersInJsonTableAndPage) {
    const BatchPlan plan = makePlan({2});
    const std::vector<TaskAttempt> attempts = {
        makeAttempt(plan, {0, 1}, "41_0", FrameRecordStatus::Rendered),
        makeAttempt(plan, {0, 1}, "45_0", FrameRecordStatus::Rendered, "finished", "2026-01-01T01:00:00Z")};
    const MergedReport merged = merge(plan, 1, {true, true}, attempts);
    const nlohmann::ordered_json json = merged.toJson();
    EXPECT_EQ(json["farm"]["rendered_twice"], nlohmann::ordered_json::array({0, 1}));
    EXPECT_EQ(json["scenes"][0]["frames"][1]["rendered_by"], nlohmann::ordered_json::array({"41_0", "45_0"}));
    EXPECT_NE(merged.table().find("rendered twice: s0.json frame 1 by 41_0, 45_0"), std::string::npos)
        << merged.table();
    EXPECT_NE(merged.html().find("class=\"twice\""), std::string::npos);
}

TEST(MergedReport, MissingFramesKeepTheLastAttemptsStatus) {
    const BatchPlan plan = makePlan({4});  // shards of 2: [0,2), [2,4)
    std::vector<TaskAttempt> attempts = {makeAttempt(plan, {0, 2}, "41_0", FrameRecordStatus::Rendered),
                                         makeAttempt(plan, {1, 2}, "41_1", FrameRecordStatus::Pending, "running")};
    attempts[1].report.scenes[0].frames[0].status = FrameRecordStatus::Rendered;
    // unit 1 says rendered but its file is gone; unit 2 rendered; unit 3 was being rendered when killed.
    const MergedReport merged = merge(plan, 2, {true, false, true, false}, attempts);
    EXPECT_EQ(merged.batch.state, "incomplete");
    const std::vector<FrameRecord>& frames = merged.batch.scenes[0].frames;
    EXPECT_EQ(frames[1].status, FrameRecordStatus::Pending);
    EXPECT_NE(frames[1].note.find("41_0 says rendered, but the file is missing"), std::string::npos) << frames[1].note;
    EXPECT_EQ(frames[3].status, FrameRecordStatus::Pending);
    EXPECT_NE(frames[3].note.find("41_1 stopped before it finished"), std::string::npos) << frames[3].note;
    EXPECT_EQ(merged.batch.scenes[0].status, SceneRecordStatus::Interrupted);
    const std::string table = merged.table();
    EXPECT_NE(table.find("shard 0: incomplete (last attempt 41_0, finished): missing s0.json frame 2"),
              std::string::npos)
        << table;
    EXPECT_NE(table.find("shard 1: incomplete (last attempt 41_1, running): missing s0.json frame 4"),
              std::string::npos)
        << table;
}

TEST(MergedReport, ASceneThatFailsToLoadIsOneFailedUnit) {
    const BatchPlan plan = makePlan({1, 0});
    const std::vector<TaskAttempt> attempts = {makeAttempt(plan, {0, 1}, "41_0", FrameRecordStatus::Rendered)};
    const MergedReport merged = merge(plan, 1, {true, false}, attempts);
    EXPECT_EQ(merged.batch.totals().failed, 1u);
    EXPECT_EQ(merged.batch.scenes[1].status, SceneRecordStatus::Failed);
    EXPECT_NE(merged.html().find("s1.json:1:1: error: broken"), std::string::npos);
}

}  // namespace
}  // namespace versor
