#include "renderer/farm/job_script.h"

#include <gtest/gtest.h>

namespace versor {
namespace {

FarmJob exampleJob() {
    FarmJob job;
    job.name = "nightly";
    job.versor = "/opt/versor/bin/versor";
    job.workdir = "/shots/seq 1";
    job.batch.scenes = {"/shots/seq 1/a.json"};
    job.batch.jobFile = "/shots/jobs.txt";
    job.batch.overrides = {{"--spp", "4"}, {"-o", "renders/it's.####.exr"}};
    job.shardCount = 4;
    job.unitCount = 7;
    job.fingerprint = "0123456789abcdef";
    job.slurm.partition = "render";
    job.slurm.timeLimit = "1:00:00";
    job.slurm.extraArguments = {"--mem=4G"};
    return job;
}

TEST(ShellQuote, LeavesPlainWordsAndQuotesTheRest) {
    EXPECT_EQ(shellQuote("/a/b-c_d.json"), "/a/b-c_d.json");
    EXPECT_EQ(shellQuote("--spp=4"), "--spp=4");
    EXPECT_EQ(shellQuote("a b"), "'a b'");
    EXPECT_EQ(shellQuote("it's"), "'it'\\''s'");
    EXPECT_EQ(shellQuote("$HOME"), "'$HOME'");
    EXPECT_EQ(shellQuote("shot.####.exr"), "'shot.####.exr'");
    EXPECT_EQ(shellQuote(""), "''");
}

TEST(FormatArrayIndices, WritesRunsAsRanges) {
    EXPECT_EQ(formatArrayIndices({0, 1, 2, 3}), "0-3");
    EXPECT_EQ(formatArrayIndices({1, 3}), "1,3");
    EXPECT_EQ(formatArrayIndices({0, 1, 2, 5, 7, 8}), "0-2,5,7-8");
    EXPECT_EQ(formatArrayIndices({6}), "6");
    EXPECT_EQ(arraySpec({0, 1, 2, 3}, 2), "0-3%2");
    EXPECT_EQ(arraySpec({1, 3}, std::nullopt), "1,3");
}

TEST(JobScript, MatchesTheGoldenText) {
    const std::string expected = R"(#!/bin/bash
# Versor farm job "nightly": batch 0123456789abcdef (7 frames) in 4 shards, one array task per shard.
# Written by `versor farm submit`; `versor farm recover` resubmits it for the shards that are
# not complete, with only their indices in --array (given on the sbatch command line).
# The shard count (4) is written here on purpose: a recovery submits only some indices
# (--array=1,3), and then SLURM_ARRAY_TASK_COUNT is that submission's task count, not the
# job's shard count, and the shards would shift.
#SBATCH --job-name=versor-nightly
#SBATCH --output=/farm/nightly/logs/%A_%a.out
#SBATCH --error=/farm/nightly/logs/%A_%a.err
#SBATCH --partition=render
#SBATCH --time=1:00:00
#SBATCH --mem=4G
set -euo pipefail
: "${SLURM_ARRAY_TASK_ID:?this script is an sbatch array job: run it with versor farm}"
# One report per task attempt, so that a retry never overwrites the first attempt's record.
attempt=${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}
if [[ "${SLURM_RESTART_COUNT:-0}" != 0 ]]; then attempt+=.r$SLURM_RESTART_COUNT; fi
cd '/shots/seq 1'
exec /opt/versor/bin/versor batch '/shots/seq 1/a.json' --job-file /shots/jobs.txt --spp 4 -o 'renders/it'\''s.####.exr' \
    --plan /farm/nightly/plan.json --shard "${SLURM_ARRAY_TASK_ID}/4" --resume --quiet \
    --report /farm/nightly/reports/"${attempt}.json"
)";
    EXPECT_EQ(makeJobScript(exampleJob(), "/farm/nightly"), expected);
}

TEST(JobScript, BakesTheShardCountInsteadOfSlurmsTaskCount) {
    FarmJob job = exampleJob();
    job.shardCount = 13;
    const std::string script = makeJobScript(job, "/farm/x");
    EXPECT_NE(script.find("--shard \"${SLURM_ARRAY_TASK_ID}/13\""), std::string::npos);
    // Mentioned in the comment only, never expanded.
    EXPECT_EQ(script.find("${SLURM_ARRAY_TASK_COUNT"), std::string::npos);
    EXPECT_EQ(script.find("$SLURM_ARRAY_TASK_COUNT"), std::string::npos);
}

TEST(JobScript, LeavesOutUnsetSlurmSettings) {
    FarmJob job = exampleJob();
    job.slurm = {};
    const std::string script = makeJobScript(job, "/farm/x");
    EXPECT_EQ(script.find("--partition"), std::string::npos);
    EXPECT_EQ(script.find("--time"), std::string::npos);
    EXPECT_EQ(script.find("#SBATCH --array"), std::string::npos) << "the array belongs on the sbatch command line";
}

}  // namespace
}  // namespace versor
