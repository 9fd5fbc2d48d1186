#include "renderer/farm/farm_submission.h"

#include <stdlib.h>

#include <gtest/gtest.h>

#include <fstream>
#include <optional>

#include "renderer/batch/plan_file.h"
#include "renderer/farm/farm_error.h"
#include "tests/unit/batch/batch_test_support.h"
#include "tests/unit/farm/farm_test_util.h"

namespace versor {
namespace {

namespace fs = std::filesystem;

using farm_test::messageOf;

// Puts a fake `sbatch` (a shell script running `body`) first on PATH for its lifetime.
class FakeSbatch {
public:
    FakeSbatch(const fs::path& folder, const std::string& body) {
        fs::create_directories(folder);
        std::ofstream(folder / "sbatch") << "#!/bin/sh\n" << body << "\n";
        fs::permissions(folder / "sbatch", fs::perms::owner_all);
        const char* path = std::getenv("PATH");
        if (path != nullptr) m_before = path;
        ::setenv("PATH", (folder.string() + ":" + m_before.value_or("")).c_str(), 1);
    }
    ~FakeSbatch() {
        if (m_before)
            ::setenv("PATH", m_before->c_str(), 1);
        else
            ::unsetenv("PATH");
    }
    FakeSbatch(const FakeSbatch&) = delete;
    FakeSbatch& operator=(const FakeSbatch&) = delete;

private:
    std::optional<std::string> m_before;
};

struct SubmitFixture {
    test::SceneFolder scenes;
    FarmSubmitRequest request;

    SubmitFixture() {
        scenes.write("a.json", test::animatedScene("a", 4));
        request.batch.scenes = {"a.json"};  // relative to the workdir
        request.shards = 2;
        request.farmDir = scenes.dir.file("farm/job");
        request.versor = "/bin/sh";  // any executable
        request.workdir = scenes.dir.path();
    }
};

TEST(PrepareFarmJob, PlansTheBatchWithAbsolutePathsAndWritesNothing) {
    SubmitFixture f;
    const PreparedFarmJob prepared = prepareFarmJob(f.request);
    EXPECT_EQ(prepared.job.batch.scenes, std::vector<std::string>{f.scenes.dir.file("a.json")});
    EXPECT_EQ(prepared.job.name, prepared.plan.fingerprint);
    EXPECT_EQ(prepared.job.unitCount, 4u);
    EXPECT_EQ(prepared.job.shardCount, 2u);
    EXPECT_EQ(prepared.dir, fs::path(f.scenes.dir.file("farm/job")));
    EXPECT_EQ(prepared.array, "0-1");
    EXPECT_NE(prepared.script.find("--shard \"${SLURM_ARRAY_TASK_ID}/2\""), std::string::npos) << prepared.script;
    EXPECT_FALSE(fs::exists(prepared.dir));
    // By default the folder is farm/<name> in the workdir, whatever the current folder.
    f.request.farmDir.reset();
    EXPECT_EQ(prepareFarmJob(f.request).dir, f.scenes.dir.path() / "farm" / prepared.plan.fingerprint);
}

TEST(PrepareFarmJob, RefusesMoreShardsThanFramesABadNameAndAnOccupiedFolder) {
    SubmitFixture f;
    f.request.shards = 5;
    EXPECT_EQ(messageOf([&] { prepareFarmJob(f.request); }),
              "--shards 5: the batch has only 4 frames; ask for at most 4 shards");
    f.request.shards = 2;
    f.request.name = "two words";
    EXPECT_EQ(messageOf([&] { prepareFarmJob(f.request); }),
              "--name \"two words\": expected a name without spaces, quotes or slashes");
    f.request.name.reset();
    writeFarmJob(*f.request.farmDir, prepareFarmJob(f.request).job);
    EXPECT_THROW(prepareFarmJob(f.request), FarmInputError);
    f.request.farmDir = f.scenes.dir.file("other");
    f.request.versor = f.scenes.dir.file("a.json");  // not executable
    EXPECT_THROW(prepareFarmJob(f.request), FarmInputError);
}

TEST(SubmitFarmJob, WritesTheFolderThenRecordsTheSubmission) {
    SubmitFixture f;
    const FakeSbatch sbatch(f.scenes.dir.path() / "bin", "echo \"$2\" > \"$(dirname \"$0\")/array\"; echo 1234");
    PreparedFarmJob prepared = prepareFarmJob(f.request);
    EXPECT_EQ(submitFarmJob(prepared), "1234");
    const FarmPaths paths{prepared.dir};
    EXPECT_TRUE(fs::is_directory(paths.reports()));
    EXPECT_TRUE(fs::is_directory(paths.logs()));
    EXPECT_EQ(readPlanFile(paths.plan().string()).fingerprint, prepared.plan.fingerprint);
    std::ifstream array(f.scenes.dir.path() / "bin/array");
    std::string given;
    std::getline(array, given);
    EXPECT_EQ(given, "--array=0-1");
    const FarmJob job = readFarmJob(prepared.dir);
    ASSERT_EQ(job.submissions.size(), 1u);
    EXPECT_EQ(job.submissions[0].jobId, "1234");
    EXPECT_EQ(job.submissions[0].array, "0-1");
    EXPECT_EQ(job.submissions[0].kind, "submit");
}

TEST(SubmitFarmJob, AFailedSbatchLeavesAFolderToRecover) {
    SubmitFixture f;
    const FakeSbatch sbatch(f.scenes.dir.path() / "bin", "echo 'no partition' >&2; exit 1");
    PreparedFarmJob prepared = prepareFarmJob(f.request);
    const std::string message = messageOf([&] { submitFarmJob(prepared); });
    EXPECT_NE(message.find("no partition"), std::string::npos) << message;
    EXPECT_NE(message.find("nothing was submitted; the job folder " + prepared.dir.string() + " is ready"),
              std::string::npos)
        << message;
    EXPECT_TRUE(readFarmJob(prepared.dir).submissions.empty());
    EXPECT_TRUE(fs::exists(FarmPaths{prepared.dir}.script()));
}

TEST(ReconcileJobPlan, RefusesAPlanOfAnotherBatchAndWarnsOfAChangedOne) {
    SubmitFixture f;
    PreparedFarmJob prepared = prepareFarmJob(f.request);
    fs::create_directories(prepared.dir);
    std::vector<std::string> warnings;
    const FarmWarning collect = [&](const std::string& w) { warnings.push_back(w); };
    // No plan.json (an older versor's folder): planned again, the same batch, no warning.
    EXPECT_EQ(reconcileJobPlan(prepared.job, prepared.dir, collect).fingerprint, prepared.plan.fingerprint);
    EXPECT_TRUE(warnings.empty());
    // The scene changed since: planned again, with a warning naming both batches.
    f.scenes.write("a.json", test::animatedScene("a", 3));
    const BatchPlan changed = reconcileJobPlan(prepared.job, prepared.dir, collect);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("the batch has changed since it was submitted (batch " + prepared.plan.fingerprint +
                               " then, " + changed.fingerprint + " now"),
              std::string::npos)
        << warnings[0];
    // A plan.json of another batch than job.json records: the folder was changed by hand.
    writePlanFile(FarmPaths{prepared.dir}.plan().string(), changed);
    EXPECT_NE(messageOf([&] { reconcileJobPlan(prepared.job, prepared.dir, collect); }).find("changed by hand"),
              std::string::npos);
}

TEST(PlanRecovery, NeedsTheJobScriptOnlyWhenThereIsAShardToResubmit) {
    SubmitFixture f;
    LoadedFarm farm;
    farm.dir = f.scenes.dir.path() / "farm/empty";
    farm.plan = farm_test::makePlan({4});
    farm.job.shardCount = 2;
    farm.state = computeFarmState(farm.plan, 2, {true, true, false, false}, {}, {});
    EXPECT_EQ(messageOf([&] { planRecovery(farm); }), farm.dir.string() + ": no job script (job.sbatch) to resubmit");
    fs::create_directories(farm.dir);
    std::ofstream(FarmPaths{farm.dir}.script()) << "#!/bin/sh\n";
    farm.job.slurm.maxRunning = 1;
    const FarmRecovery recovery = planRecovery(farm);
    EXPECT_EQ(recovery.shards, std::vector<std::size_t>{1});
    EXPECT_EQ(recovery.array, "1%1");
    farm.state = computeFarmState(farm.plan, 2, {true, true, true, true}, {}, {});
    EXPECT_TRUE(planRecovery(farm).shards.empty());
}

}  // namespace
}  // namespace versor
