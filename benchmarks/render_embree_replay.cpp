#include "benchmarks/render_embree_replay.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <chrono>
#include <ctime>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include "renderer/core/denormals_flushed_to_zero.h"

namespace versor::bench {

namespace {

// Records per task: the renderer's threads trace a 16x16 tile each, thousands of rays in a
// row; runs of this length keep the replay's per-thread order as coherent as the render's.
constexpr std::size_t kGrain = 1024;

RTCIntersectContext makeContext(unsigned flags) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = static_cast<RTCIntersectContextFlags>(flags);
    return context;
}

// Traces one closest-hit record; returns true if Embree's answer matches the recorded one.
template <ReplayEntry kEntry>
bool traceClosest(RTCScene scene, const ClosestRayRecord& record) {
    RTCIntersectContext context = makeContext(record.contextFlags);
    RTCRayHit rayHit;
    rayHit.ray = record.ray;
    rayHit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rayHit.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    if constexpr (kEntry == ReplayEntry::Embree)
        realIntersect1(scene, &context, &rayHit);
    else
        rtcIntersect1(scene, &context, &rayHit);
    if (rayHit.hit.geomID != record.geomId) return false;
    if (record.geomId == RTC_INVALID_GEOMETRY_ID) return true;
    return std::bit_cast<unsigned>(rayHit.ray.tfar) == std::bit_cast<unsigned>(record.hitT) &&
           rayHit.hit.primID == record.primId && rayHit.hit.instID[0] == record.instId;
}

template <ReplayEntry kEntry>
bool traceShadow(RTCScene scene, const ShadowRayRecord& record) {
    RTCIntersectContext context = makeContext(record.contextFlags);
    RTCRay ray = record.ray;
    if constexpr (kEntry == ReplayEntry::Embree)
        realOccluded1(scene, &context, &ray);
    else
        rtcOccluded1(scene, &context, &ray);
    return (ray.tfar < 0.0f) == record.occluded;
}

// One pass over all records; returns the number of mismatches when `check`, else 0 (the answer
// is then still consumed, so the compiler cannot drop the calls: they write through pointers
// into Embree anyway).
template <class Record, class Trace>
std::size_t runPass(tbb::task_arena& arena, std::span<const Record> records, bool check, Trace trace) {
    std::atomic<std::size_t> mismatches{0};
    arena.execute([&] {
        tbb::parallel_for(
            tbb::blocked_range<std::size_t>(0, records.size(), kGrain),
            [&](const tbb::blocked_range<std::size_t>& range) {
                // The renderer's floating-point mode (denormals flushed), for a comparable replay.
                const DenormalsFlushedToZero flushed;
                std::size_t bad = 0;
                for (std::size_t i = range.begin(); i != range.end(); ++i) bad += trace(records[i]) ? 0 : 1;
                if (check && bad) mismatches.fetch_add(bad, std::memory_order_relaxed);
            },
            tbb::simple_partitioner());
    });
    return mismatches.load();
}

double medianOf(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return values.empty() ? 0.0 : values[values.size() / 2];
}

template <class Record, class Trace>
ReplayTiming replay(std::span<const Record> records, int threads, int passes, Trace trace) {
    tbb::task_arena arena(threads);
    ReplayTiming timing;
    timing.rays = records.size();
    timing.mismatches = runPass(arena, records, true, trace);
    for (int pass = 0; pass < passes; ++pass) {
        const double cpuStart = processCpuSeconds();
        const auto start = std::chrono::steady_clock::now();
        runPass(arena, records, false, trace);
        timing.passSeconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        timing.passCpuSeconds.push_back(processCpuSeconds() - cpuStart);
    }
    timing.medianSeconds = medianOf(timing.passSeconds);
    timing.medianCpuSeconds = medianOf(timing.passCpuSeconds);
    return timing;
}

}  // namespace

double processCpuSeconds() {
    timespec now{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
    return double(now.tv_sec) + 1e-9 * double(now.tv_nsec);
}

ReplayTiming replayClosest(RTCScene scene, std::span<const ClosestRayRecord> records, int threads, int passes,
                           ReplayEntry entry) {
    if (entry == ReplayEntry::Embree)
        return replay(records, threads, passes,
                      [scene](const ClosestRayRecord& r) { return traceClosest<ReplayEntry::Embree>(scene, r); });
    return replay(records, threads, passes,
                  [scene](const ClosestRayRecord& r) { return traceClosest<ReplayEntry::Hook>(scene, r); });
}

ReplayTiming replayShadow(RTCScene scene, std::span<const ShadowRayRecord> records, int threads, int passes,
                          ReplayEntry entry) {
    if (entry == ReplayEntry::Embree)
        return replay(records, threads, passes,
                      [scene](const ShadowRayRecord& r) { return traceShadow<ReplayEntry::Embree>(scene, r); });
    return replay(records, threads, passes,
                  [scene](const ShadowRayRecord& r) { return traceShadow<ReplayEntry::Hook>(scene, r); });
}

}  // namespace versor::bench
