#include "renderer/farm/farm_job.h"

#include <gtest/gtest.h>

#include <fstream>

#include "renderer/batch/batch_error.h"
#include "renderer/farm/farm_error.h"
#include "tests/unit/farm/farm_test_util.h"
#include "tests/unit/image/temp_dir.h"

namespace versor {
namespace {

namespace fs = std::filesystem;

using farm_test::messageOf;
using test::TempDir;

FarmJob exampleJob() {
    FarmJob job;
    job.name = "j";
    job.versor = "/bin/versor";
    job.workdir = "/w";
    job.batch.scenes = {"/w/a.json", "/w/b.json"};
    job.batch.overrides = {{"--spp", "2"}};
    job.batch.claimTimeoutSeconds = 30;
    job.shardCount = 4;
    job.unitCount = 7;
    job.fingerprint = "00aa11bb22cc33dd";
    job.slurm.maxRunning = 2;
    job.slurm.extraArguments = {"--mem=1G"};
    job.submissions = {{"41", "0-3", "submit", "2026-01-01T00:00:00Z"},
                       {"45", "1,3", "recover", "2026-01-01T01:00:00Z"}};
    return job;
}

TEST(FarmJob, WritesAndReadsBackEveryField) {
    TempDir dir;
    const FarmJob job = exampleJob();
    writeFarmJob(dir.path(), job);
    EXPECT_EQ(readFarmJob(dir.path()), job);
}

TEST(FarmJob, BatchArgumentsComeBackAsTheCommandLine) {
    const FarmJob job = exampleJob();
    EXPECT_EQ(job.batch.toArguments(),
              (std::vector<std::string>{"/w/a.json", "/w/b.json", "--spp", "2", "--claim-timeout", "30"}));
    EXPECT_EQ(job.batch.sceneOverrides().samplesPerPixel, 2);
}

TEST(FarmJob, TheDenoiseFlagsAreFlagsOfTheBatchAndDenoiseModesOfItsOverrides) {
    FarmBatchArguments batch;
    batch.scenes = {"/w/a.json"};
    batch.overrides = {{"--denoise-temporal", "on"}};
    EXPECT_EQ(batch.toArguments(), (std::vector<std::string>{"/w/a.json", "--denoise-temporal"}));
    EXPECT_EQ(batch.sceneOverrides().denoise, DenoiseMode::Temporal);
    batch.overrides = {{"--denoise", "on"}};
    EXPECT_EQ(batch.toArguments(), (std::vector<std::string>{"/w/a.json", "--denoise"}));
    EXPECT_EQ(batch.sceneOverrides().denoise, DenoiseMode::EachFrame);
}

TEST(FarmJob, BadOverrideIsABatchInputError) {
    FarmBatchArguments batch;
    batch.overrides = {{"--spp", "0"}};
    EXPECT_THROW(batch.sceneOverrides(), BatchInputError);
    batch.overrides = {{"--bogus", "1"}};
    EXPECT_NE(messageOf([&] { batch.sceneOverrides(); }).find("--bogus"), std::string::npos);
}

TEST(ReadFarmJob, NamesAFolderThatIsNotAFarmFolder) {
    TempDir dir;
    EXPECT_NE(messageOf([&] { readFarmJob(dir.path() / "nope"); }).find("not a farm folder: no such folder"),
              std::string::npos);
    EXPECT_NE(messageOf([&] { readFarmJob(dir.path()); }).find("holds no job.json"), std::string::npos);
    std::ofstream(dir.path() / "file") << "x";
    EXPECT_THROW(readFarmJob(dir.path() / "file"), FarmInputError);
}

TEST(ReadFarmJob, NamesTheFileAndFieldOfACorruptRecord) {
    TempDir dir;
    std::ofstream(dir.path() / "job.json") << "{\"format\": \"versor-farm-job\", \"version\": 1,";
    const std::string truncated = messageOf([&] { readFarmJob(dir.path()); });
    EXPECT_NE(truncated.find((dir.path() / "job.json").string() + ": not valid JSON"), std::string::npos) << truncated;

    nlohmann::ordered_json json = exampleJob().toJson();
    json["shards"] = "four";
    std::ofstream(dir.path() / "job.json", std::ios::trunc) << json.dump();
    const std::string wrongType = messageOf([&] { readFarmJob(dir.path()); });
    EXPECT_NE(wrongType.find("shards: expected a whole number, found \"four\""), std::string::npos) << wrongType;

    std::ofstream(dir.path() / "job.json", std::ios::trunc) << "{\"format\": \"versor-batch-report\"}";
    EXPECT_NE(messageOf([&] { readFarmJob(dir.path()); }).find("expected a versor farm job"), std::string::npos);
}

}  // namespace
}  // namespace versor
