#include "tools/batch_dry_run.h"

#include <chrono>
#include <cstdio>
#include <optional>
#include <vector>

#include <fmt/core.h>

#include "renderer/batch/batch_estimate.h"
#include "renderer/core/duration_text.h"
#include "renderer/core/exception_message.h"
#include "renderer/core/plural.h"
#include "renderer/core/seconds_since.h"
#include "renderer/render/sequence_renderer.h"
#include "renderer/sequence/frame_list.h"

namespace versor::tools {

namespace {

std::string framesOrNone(const std::vector<std::int32_t>& frames) {
    return frames.empty() ? "none" : formatFrameList(frames);
}

// What the dry run learned about one job of the shard.
struct JobListing {
    std::vector<std::size_t> frameIndices;  // the shard's frames of the job, into PlannedJob::frames
    std::vector<std::int32_t> complete, toRender;
    std::optional<JobEstimate> estimate;
};

// Loads the job's scene when --resume or --estimate needs it, as the run would; fills `listing`.
// Returns false when the probe was interrupted; throws what loading or building throws.
bool inspectJob(const PlannedJob& job, JobListing& listing, const DryRunOptions& options) {
    for (const std::size_t f : listing.frameIndices) listing.toRender.push_back(job.frames[f]);
    if (!options.resume && !options.estimate) return true;
    const auto loadStart = std::chrono::steady_clock::now();
    Scene scene = loadPlannedScene(job);
    const double loadSeconds = secondsSince(loadStart);
    if (options.resume) {
        listing.toRender.clear();
        for (const std::size_t f : listing.frameIndices)
            (frameAlreadyComplete(scene, job.frames[f], job.outputPaths[f]) ? listing.complete : listing.toRender)
                .push_back(job.frames[f]);
    }
    if (!options.estimate || listing.toRender.empty()) return true;
    listing.estimate =
        estimateJob(std::move(scene), loadSeconds, listing.toRender.front(), listing.toRender.size(), options.cancel);
    return listing.estimate.has_value();
}

std::string describe(const PlannedJob& job, const JobListing& listing, const DryRunOptions& options) {
    std::vector<std::int32_t> frames;
    for (const std::size_t f : listing.frameIndices) frames.push_back(job.frames[f]);
    const std::string& first = job.outputPaths[listing.frameIndices.front()];
    const std::string& last = job.outputPaths[listing.frameIndices.back()];
    std::string line = fmt::format("{}: frames {} -> {}{}", job.job.scenePath, formatFrameList(frames), first,
                                   frames.size() > 1 ? " ... " + last : "");
    if (options.resume)
        line +=
            fmt::format("; {} complete, {} to render", framesOrNone(listing.complete), framesOrNone(listing.toRender));
    if (const std::optional<JobEstimate>& e = listing.estimate)
        line += fmt::format("; about {} (probe: {}x{} at {} spp in {})", formatSeconds(e->seconds), e->probeWidth,
                            e->probeHeight, e->probeSamplesPerPixel, formatSeconds(e->probeSeconds));
    return line;
}

}  // namespace

int printDryRun(const BatchPlan& plan, ShardSpec shard, const DryRunOptions& options) {
    bool allLoad = true;
    std::size_t frames = 0, toRender = 0;
    double seconds = 0;
    const UnitRange range = shardUnits(plan.units.size(), shard);
    fmt::print("shard {} of job {}: units {}-{} of {}\n", shard.toString(), plan.fingerprint, range.begin, range.end,
               plan.units.size());
    std::fflush(stdout);
    for (std::size_t u = range.begin; u < range.end;) {
        const std::size_t jobIndex = plan.units[u].job;
        const PlannedJob& job = plan.jobs[jobIndex];
        JobListing listing;
        for (; u < range.end && plan.units[u].job == jobIndex; ++u)
            if (!job.failed()) listing.frameIndices.push_back(plan.units[u].frameIndex);
        std::string error = job.error;
        if (!job.failed()) {
            try {
                if (!inspectJob(job, listing, options)) {
                    fmt::print(stderr, "versor: interrupted during {}'s probe; nothing was written\n",
                               job.job.scenePath);
                    return 130;
                }
            } catch (const std::exception& e) {
                error = describeException(e);
            }
        }
        if (!error.empty()) {
            allLoad = false;
            fmt::print("{}: fails to load\n", job.job.scenePath);
            fmt::print(stderr, "versor: error: scene {} ({}) failed: {}\n", job.job.scenePath, job.job.origin, error);
            continue;
        }
        frames += listing.frameIndices.size();
        toRender += listing.toRender.size();
        if (listing.estimate) seconds += listing.estimate->seconds;
        // A probe takes a while: each job's line as soon as it is known.
        fmt::print("{}\n", describe(job, listing, options));
        std::fflush(stdout);
    }
    if (options.resume || options.estimate)
        fmt::print("total: {} of {} to render{}\n", toRender, plural(frames, "frame"),
                   options.estimate ? fmt::format(", about {}", formatSeconds(seconds)) : "");
    return allLoad ? 0 : 1;
}

}  // namespace versor::tools
