// Shard assignment: every unit in exactly one shard, contiguous and balanced, a pure function of
// (unit count, index, count); and the "I/N" syntax with 0-based indices.
#include "renderer/batch/shard.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "renderer/batch/batch_error.h"

namespace versor {
namespace {

TEST(ShardSpec, ParsesZeroBasedIndexOverCount) {
    EXPECT_EQ(ShardSpec::parse("3/8"), (ShardSpec{3, 8}));
    EXPECT_EQ(ShardSpec::parse("0/1"), (ShardSpec{0, 1}));
    EXPECT_EQ(ShardSpec::parse("3/8").toString(), "3/8");
    EXPECT_TRUE(ShardSpec{}.isWhole());
    for (const char* bad : {"8/8", "1/0", "3", "3/", "/8", "-1/8", "a/8", "3/8/2", " 3/8", "3/1000001"})
        EXPECT_THROW(ShardSpec::parse(bad), BatchInputError) << bad;
    try {
        ShardSpec::parse("8/8");
        FAIL();
    } catch (const BatchInputError& e) {
        EXPECT_STREQ(e.what(),
                     "--shard 8/8: the shard index must be from 0 to 7 (shards are numbered from 0, as Slurm's "
                     "--array=0-7 numbers its tasks)");
    }
}

TEST(ShardUnits, EveryUnitIsInExactlyOneShardAndShardsAreBalanced) {
    std::mt19937 random(17);
    for (int trial = 0; trial < 300; ++trial) {
        const std::size_t units = random() % 200, count = 1 + random() % 40;
        std::vector<int> owners(units, 0);
        std::size_t expectedBegin = 0, smallest = units, largest = 0;
        for (std::size_t i = 0; i < count; ++i) {
            const UnitRange range = shardUnits(units, {i, count});
            EXPECT_EQ(range.begin, expectedBegin) << "shards must tile the list in order";
            expectedBegin = range.end;
            for (std::size_t u = range.begin; u < range.end; ++u) ++owners[u];
            smallest = std::min(smallest, range.size());
            largest = std::max(largest, range.size());
            EXPECT_EQ(shardUnits(units, {i, count}), range) << "deterministic";
        }
        EXPECT_EQ(expectedBegin, units);
        for (std::size_t u = 0; u < units; ++u) EXPECT_EQ(owners[u], 1) << "unit " << u;
        EXPECT_LE(largest - smallest, 1u) << units << " units in " << count << " shards";
    }
}

TEST(ShardUnits, KnownSplits) {
    EXPECT_EQ(shardUnits(10, {0, 3}), (UnitRange{0, 3}));
    EXPECT_EQ(shardUnits(10, {1, 3}), (UnitRange{3, 6}));
    EXPECT_EQ(shardUnits(10, {2, 3}), (UnitRange{6, 10}));
    EXPECT_EQ(shardUnits(2, {0, 4}).size(), 0u);  // more shards than units: some are empty
    EXPECT_EQ(shardUnits(0, {0, 1}).size(), 0u);
    // No overflow for huge batches.
    const std::size_t huge = std::size_t(1) << 62;
    EXPECT_EQ(shardUnits(huge, {kMaxShardCount - 1, kMaxShardCount}).end, huge);
}

}  // namespace
}  // namespace versor
