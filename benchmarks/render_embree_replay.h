// Times raw Embree on recorded rays: the same single-ray calls the renderer made
// (rtcIntersect1 / rtcOccluded1, same rays, same context flags, same committed scene), with no
// renderer code around them, on a fixed number of TBB threads. The first pass also checks
// Embree's answers against the recorded ones, proving the replay traces what the render traced.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "benchmarks/render_ray_recorder.h"

namespace versor::bench {

/// Which function a replay calls.
enum class ReplayEntry {
    /// libembree3's functions directly: the raw Embree figure.
    Embree,
    /// This program's rtcIntersect1 / rtcOccluded1 hooks (not recording): the renderer's path,
    /// to measure what the hooks add to the render.
    Hook,
};

/// CPU seconds used by every thread of this process so far (CLOCK_PROCESS_CPUTIME_ID).
double processCpuSeconds();

struct ReplayTiming {
    /// Rays per pass.
    std::size_t rays = 0;
    /// Wall seconds of each timed pass (the checking pass is not among them).
    std::vector<double> passSeconds;
    /// Median of passSeconds.
    double medianSeconds = 0;
    /// Process CPU seconds (all threads) of each timed pass: unlike wall time, not inflated when
    /// other processes take the cores.
    std::vector<double> passCpuSeconds;
    /// Median of passCpuSeconds.
    double medianCpuSeconds = 0;
    /// Rays whose answer differed from the recorded one (hit distance bits, geometry, primitive,
    /// instance; or occlusion): 0 unless the replay does not trace what the render traced.
    std::size_t mismatches = 0;

    /// rays / medianSeconds.
    double raysPerSecond() const { return medianSeconds > 0 ? double(rays) / medianSeconds : 0.0; }
};

/// One checking pass, then `passes` timed passes of every record on `threads` TBB workers, each
/// taking contiguous runs of records in their recorded order. Requires passes >= 1.
ReplayTiming replayClosest(RTCScene scene, std::span<const ClosestRayRecord> records, int threads, int passes,
                           ReplayEntry entry);

/// As replayClosest, for shadow rays.
ReplayTiming replayShadow(RTCScene scene, std::span<const ShadowRayRecord> records, int threads, int passes,
                          ReplayEntry entry);

}  // namespace versor::bench
