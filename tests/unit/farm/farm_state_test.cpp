#include "renderer/farm/farm_state.h"

#include <gtest/gtest.h>

#include "tests/unit/farm/farm_test_util.h"

namespace versor {
namespace {

using farm_test::makeAttempt;
using farm_test::makePlan;

// Plan {3, 2}: units 0-2 are s0.json frames 1-3, units 3-4 s1.json frames 1-2. In 3 shards:
// [0,1), [1,3), [3,5).
const BatchPlan kPlan = makePlan({3, 2});

TEST(FarmState, EveryUnitOnDiskIsCompleteWhateverTheReports) {
    const FarmState state = computeFarmState(kPlan, 3, std::vector<bool>(5, true), {}, {});
    EXPECT_TRUE(state.complete());
    EXPECT_TRUE(state.shardsToRecover().empty());
    for (const ShardState& shard : state.shards) EXPECT_EQ(shard.status, ShardStatus::Complete);
}

TEST(FarmState, TellsNeverRanIncompleteFailedAndQueuedApart) {
    std::vector<TaskAttempt> attempts = {
        makeAttempt(kPlan, {0, 3}, "41_0", FrameRecordStatus::Rendered),
        makeAttempt(kPlan, {1, 3}, "41_1", FrameRecordStatus::Interrupted, "interrupted"),
    };
    attempts.back().report.scenes[0].frames[0].status = FrameRecordStatus::Rendered;  // unit 1 done, unit 2 not
    const std::vector<bool> disk = {true, true, false, false, false};
    FarmState state = computeFarmState(kPlan, 3, disk, attempts, {});
    EXPECT_EQ(state.shards[0].status, ShardStatus::Complete);
    EXPECT_EQ(state.shards[1].status, ShardStatus::Incomplete);
    EXPECT_EQ(state.shards[1].missing, (std::vector<std::size_t>{2}));
    EXPECT_EQ(state.shards[1].lastState, "interrupted");
    EXPECT_EQ(state.shards[2].status, ShardStatus::NeverRan);
    EXPECT_EQ(state.shardsToRecover(), (std::vector<std::size_t>{1, 2}));
    EXPECT_EQ(describeUnits(kPlan, state.shards[2].missing), "s1.json frames 1-2");

    state = computeFarmState(kPlan, 3, disk, attempts, {2});
    EXPECT_EQ(state.shards[2].status, ShardStatus::Queued);
    EXPECT_EQ(state.shardsToRecover(), (std::vector<std::size_t>{1}));

    attempts.push_back(makeAttempt(kPlan, {2, 3}, "41_2", FrameRecordStatus::Failed));
    attempts.back().report.scenes[0].frames[0].error = "cannot write";
    state = computeFarmState(kPlan, 3, disk, attempts, {});
    EXPECT_EQ(state.shards[2].status, ShardStatus::Failed);
    EXPECT_EQ(state.units[3].error, "cannot write");
}

TEST(FarmState, LaterAttemptDecidesAndRenderersAccumulate) {
    const std::vector<TaskAttempt> attempts = {
        makeAttempt(kPlan, {1, 3}, "41_1", FrameRecordStatus::Failed, "finished", "2026-01-01T00:00:00Z"),
        makeAttempt(kPlan, {1, 3}, "45_1", FrameRecordStatus::Rendered, "finished", "2026-01-01T01:00:00Z"),
    };
    const FarmState state = computeFarmState(kPlan, 3, {false, true, true, false, false}, attempts, {});
    EXPECT_EQ(state.shards[1].status, ShardStatus::Complete);
    EXPECT_EQ(state.shards[1].attempts, (std::vector<std::string>{"41_1", "45_1"}));
    EXPECT_EQ(state.units[1].lastStatus, FrameRecordStatus::Rendered);
    EXPECT_EQ(state.units[1].renderedBy, (std::vector<std::string>{"45_1"}));
    EXPECT_TRUE(state.renderedTwice().empty());
}

TEST(FarmState, FlagsAUnitRenderedByTwoAttempts) {
    const std::vector<TaskAttempt> attempts = {
        makeAttempt(kPlan, {2, 3}, "41_2", FrameRecordStatus::Rendered),
        makeAttempt(kPlan, {2, 3}, "45_2", FrameRecordStatus::Rendered),
    };
    const FarmState state = computeFarmState(kPlan, 3, std::vector<bool>(5, true), attempts, {});
    EXPECT_EQ(state.renderedTwice(), (std::vector<std::size_t>{3, 4}));
    EXPECT_EQ(state.units[3].renderedBy, (std::vector<std::string>{"41_2", "45_2"}));
}

TEST(FarmState, ASceneThatFailsToLoadFailsItsShard) {
    const BatchPlan plan = makePlan({2, 0});
    const FarmState state = computeFarmState(plan, 2, {true, true, false},
                                             {makeAttempt(plan, {1, 2}, "41_1", FrameRecordStatus::Rendered)}, {});
    EXPECT_EQ(state.shards[1].status, ShardStatus::Failed);
    EXPECT_EQ(state.units[2].error, "s1.json:1:1: error: broken");
    EXPECT_EQ(describeUnits(plan, {1, 2}), "s0.json frame 2, s1.json (fails to load)");
}

TEST(FarmState, LeavesOutReportsOfAnotherBatchOrShardCountWithANote) {
    const BatchPlan other = makePlan({3, 2}, "ffffffffffffffff");
    const std::vector<TaskAttempt> attempts = {
        makeAttempt(other, {0, 3}, "41_0", FrameRecordStatus::Rendered),
        makeAttempt(kPlan, {0, 2}, "42_0", FrameRecordStatus::Rendered),
    };
    const FarmState state = computeFarmState(kPlan, 3, std::vector<bool>(5, false), attempts, {});
    ASSERT_EQ(state.notes.size(), 2u);
    EXPECT_NE(state.notes[0].find("41_0.json: left out: it is of batch ffffffffffffffff"), std::string::npos)
        << state.notes[0];
    EXPECT_NE(state.notes[1].find("shard 0/2"), std::string::npos) << state.notes[1];
    EXPECT_EQ(state.shards[0].status, ShardStatus::NeverRan);
    EXPECT_TRUE(state.units[0].renderedBy.empty());
}

TEST(ResolveIn, JoinsOnlyRelativePaths) {
    EXPECT_EQ(resolveIn("/w", "out/a.exr"), std::filesystem::path("/w/out/a.exr"));
    EXPECT_EQ(resolveIn("/w", "/abs/a.exr"), std::filesystem::path("/abs/a.exr"));
}

}  // namespace
}  // namespace versor
