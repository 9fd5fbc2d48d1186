#include "renderer/batch/shard.h"

#include <charconv>
#include <optional>

#include <fmt/format.h>

#include "renderer/batch/batch_error.h"

namespace versor {

namespace {

std::optional<std::size_t> parseCount(std::string_view text) {
    std::size_t value = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, error] = std::from_chars(text.data(), end, value);
    if (text.empty() || error != std::errc() || ptr != end) return std::nullopt;
    return value;
}

}  // namespace

ShardSpec ShardSpec::parse(std::string_view text, std::string_view origin) {
    const std::size_t slash = text.find('/');
    const std::optional<std::size_t> index =
        slash == std::string_view::npos ? std::nullopt : parseCount(text.substr(0, slash));
    const std::optional<std::size_t> count =
        slash == std::string_view::npos ? std::nullopt : parseCount(text.substr(slash + 1));
    if (!index || !count)
        throw BatchInputError(
            fmt::format("{} {}: expected INDEX/COUNT such as 3/8 (shard 3 of 8, numbered from 0)", origin, text));
    if (*count == 0 || *count > kMaxShardCount)
        throw BatchInputError(
            fmt::format("{} {}: the shard count must be from 1 to {}, found {}", origin, text, kMaxShardCount, *count));
    if (*index >= *count)
        throw BatchInputError(
            fmt::format("{} {}: the shard index must be from 0 to {} (shards are numbered from 0, as "
                        "Slurm's --array=0-{} numbers its tasks)",
                        origin, text, *count - 1, *count - 1));
    return {*index, *count};
}

std::string ShardSpec::toString() const { return fmt::format("{}/{}", index, count); }

UnitRange shardUnits(std::size_t unitCount, ShardSpec shard) {
    // floor(i*N/n) without overflow: with N = q*n + r it is i*q + floor(i*r/n), and i*r < n*n
    // fits in 64 bits for any n up to kMaxShardCount.
    const std::size_t q = unitCount / shard.count, r = unitCount % shard.count;
    const auto boundary = [&](std::size_t i) { return i * q + i * r / shard.count; };
    return {boundary(shard.index), boundary(shard.index + 1)};
}

}  // namespace versor
