#include "renderer/farm/task_attempt.h"

#include <gtest/gtest.h>

#include <fstream>

#include "tests/unit/farm/farm_test_util.h"
#include "tests/unit/image/temp_dir.h"

namespace versor {
namespace {

namespace fs = std::filesystem;

using test::TempDir;

TEST(ParseBatchReport, ReadsBackWhatTheBatchWrites) {
    const BatchPlan plan = farm_test::makePlan({3, 0, 2});
    TaskAttempt attempt = farm_test::makeAttempt(plan, {0, 1}, "41_0", FrameRecordStatus::Rendered);
    attempt.report.scenes[0].frames[1].error = "boom";
    attempt.report.scenes[0].frames[1].status = FrameRecordStatus::Failed;
    attempt.report.finished = "2026-01-01T00:01:00Z";
    const BatchReport back = parseBatchReport(attempt.report.toJson(), "r.json");
    EXPECT_EQ(back.toJson(), attempt.report.toJson());
    EXPECT_EQ(back.scenes[1].status, SceneRecordStatus::Failed);
    EXPECT_EQ(back.scenes[0].frames[1].error, "boom");
}

TEST(ParseBatchReport, ReadsBackTheTemporalPassAndAReportWithoutIt) {
    const BatchPlan plan = farm_test::makePlan({3, 2});
    TaskAttempt attempt = farm_test::makeAttempt(plan, {0, 1}, "41_0", FrameRecordStatus::Rendered);
    attempt.report.scenes[0].temporalDenoise = TemporalPassRecord{TemporalPassStatus::LeftToOther, "1-3", 0, 0};
    attempt.report.scenes[1].temporalDenoise = TemporalPassRecord{TemporalPassStatus::Done, "1-2", 2, 0.25};
    nlohmann::ordered_json json = attempt.report.toJson();
    EXPECT_EQ(json["scenes"][0]["temporal_denoise"]["status"], "left-to-other");
    BatchReport back = parseBatchReport(json, "r.json");
    EXPECT_EQ(back.scenes[0].temporalDenoise, attempt.report.scenes[0].temporalDenoise);
    EXPECT_EQ(back.scenes[1].temporalDenoise, attempt.report.scenes[1].temporalDenoise);
    EXPECT_EQ(back.toJson(), json);

    // null, or absent (a report of a versor before the pass was recorded): no pass.
    json["scenes"][0]["temporal_denoise"] = nullptr;
    json["scenes"][1].erase("temporal_denoise");
    back = parseBatchReport(json, "r.json");
    EXPECT_FALSE(back.scenes[0].temporalDenoise);
    EXPECT_FALSE(back.scenes[1].temporalDenoise);

    json["scenes"][0]["temporal_denoise"] = {
        {"status", "half-done"}, {"frames", "1-3"}, {"denoised", 0}, {"seconds", 0}};
    EXPECT_NE(farm_test::messageOf([&] { parseBatchReport(json, "r.json"); })
                  .find("r.json: scenes[0].temporal_denoise.status: expected a status such as \"pending\", found "
                        "\"half-done\""),
              std::string::npos)
        << farm_test::messageOf([&] { parseBatchReport(json, "r.json"); });
    json["scenes"][0]["temporal_denoise"] = "done";
    EXPECT_NE(farm_test::messageOf([&] {
                  parseBatchReport(json, "r.json");
              }).find("r.json: scenes[0].temporal_denoise: expected an object or null, found \"done\""),
              std::string::npos);
}

TEST(ReadTaskAttempts, OrdersByStartTimeAndSkipsTemporaries) {
    TempDir dir;
    const BatchPlan plan = farm_test::makePlan({4});
    farm_test::makeAttempt(plan, {1, 2}, "50_1", FrameRecordStatus::Rendered, "finished", "2026-01-02T00:00:00Z")
        .report.write((dir.path() / "50_1.json").string());
    farm_test::makeAttempt(plan, {1, 2}, "41_1", FrameRecordStatus::Interrupted, "interrupted", "2026-01-01T00:00:00Z")
        .report.write((dir.path() / "41_1.json").string());
    std::ofstream(dir.path() / ".41_1.json.123-0.tmp") << "{";
    std::ofstream(dir.path() / "notes.txt") << "not a report";
    const std::vector<TaskAttempt> attempts = readTaskAttempts(dir.path());
    ASSERT_EQ(attempts.size(), 2u);
    EXPECT_EQ(attempts[0].name, "41_1");
    EXPECT_EQ(attempts[1].name, "50_1");
    EXPECT_EQ(attempts[1].report.shard, (ShardSpec{1, 2}));
    EXPECT_TRUE(readTaskAttempts(dir.path() / "missing").empty());
}

TEST(ReadTaskAttempts, NamesTheFileOfACorruptReport) {
    TempDir dir;
    std::ofstream(dir.path() / "41_0.json") << "{\"format\": \"versor-batch-report\", \"ver";
    try {
        readTaskAttempts(dir.path());
        FAIL() << "expected a ReportFormatError";
    } catch (const ReportFormatError& e) {
        EXPECT_NE(std::string(e.what()).find((dir.path() / "41_0.json").string() + ": not valid JSON"),
                  std::string::npos)
            << e.what();
    }
    const BatchPlan plan = farm_test::makePlan({2});
    nlohmann::ordered_json json =
        farm_test::makeAttempt(plan, {0, 1}, "x", FrameRecordStatus::Rendered).report.toJson();
    json["scenes"][0]["frames"][1]["status"] = "done-ish";
    std::ofstream(dir.path() / "41_0.json", std::ios::trunc) << json.dump();
    try {
        readTaskAttempts(dir.path());
        FAIL() << "expected a ReportFormatError";
    } catch (const ReportFormatError& e) {
        EXPECT_NE(std::string(e.what()).find("41_0.json: scenes[0].frames[1].status: expected a status"),
                  std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace versor
