// Splitting a batch over machines: the batch is the flat list of its units (every frame of every
// scene, in job order), and shard i of n renders one contiguous run of that list. The split is a
// pure function of the unit count, i and n, so any number of workers started anywhere with the
// same job list agree on it without talking to each other, and a later tool can tell from i and
// n alone which units a shard had.
//
// Shard i of n gets units [floor(i*N/n), floor((i+1)*N/n)): the shards' sizes differ by at most
// one, every unit is in exactly one shard, and since the runs are contiguous each shard holds
// whole runs of frames of few scenes (so each scene's meshes are built once per shard, and at
// most n-1 scenes are split between two shards).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace versor {

/// The most shards a batch may be split into.
inline constexpr std::size_t kMaxShardCount = 1'000'000;

/// Shard `index` of `count`, 0-based: 0 <= index < count (Slurm's `--array=0-7` gives
/// SLURM_ARRAY_TASK_ID 0 to 7 and SLURM_ARRAY_TASK_COUNT 8, so `--shard ID/COUNT` fits).
struct ShardSpec {
    std::size_t index = 0;
    std::size_t count = 1;

    /// Parses "I/N". Throws BatchInputError naming `origin` for anything else, for N of 0 or
    /// beyond kMaxShardCount, and for I >= N (saying that shards are numbered from 0).
    static ShardSpec parse(std::string_view text, std::string_view origin = "--shard");

    /// "I/N".
    std::string toString() const;
    /// Whether this is the whole batch (0/1).
    bool isWhole() const { return count == 1; }

    bool operator==(const ShardSpec&) const = default;
};

/// A half-open range [begin, end) of unit indices.
struct UnitRange {
    std::size_t begin = 0;
    std::size_t end = 0;

    std::size_t size() const { return end - begin; }
    bool contains(std::size_t unit) const { return unit >= begin && unit < end; }
    bool operator==(const UnitRange&) const = default;
};

/// The units of `shard` among `unitCount` (see the file comment).
UnitRange shardUnits(std::size_t unitCount, ShardSpec shard);

}  // namespace versor
