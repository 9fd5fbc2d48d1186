#include "benchmarks/render_ray_recorder.h"

#include <dlfcn.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <vector>

#include "renderer/core/error.h"

namespace versor::bench {

namespace {

using Intersect1Fn = void (*)(RTCScene, RTCIntersectContext*, RTCRayHit*);
using Intersect1MFn = void (*)(RTCScene, RTCIntersectContext*, RTCRayHit*, unsigned, size_t);
using Occluded1Fn = void (*)(RTCScene, RTCIntersectContext*, RTCRay*);

// The next definition after this program's own, i.e. libembree3's, or nullptr (reported by
// requireEmbreeFunctions). Looked up before main, and so before any ray is traced.
template <class Fn>
Fn nextDefinition(const char* name) {
    return reinterpret_cast<Fn>(dlsym(RTLD_NEXT, name));
}

const Intersect1Fn g_realIntersect1 = nextDefinition<Intersect1Fn>("rtcIntersect1");
const Intersect1MFn g_realIntersect1M = nextDefinition<Intersect1MFn>("rtcIntersect1M");
const Occluded1Fn g_realOccluded1 = nextDefinition<Occluded1Fn>("rtcOccluded1");

// One thread's records of one recording.
struct ThreadRecords {
    RTCScene scene = nullptr;
    bool severalScenes = false;
    std::uint64_t closestSeen = 0, shadowSeen = 0;
    std::vector<ClosestRayRecord> closest;
    std::vector<ShadowRayRecord> shadow;
};

std::atomic<bool> g_recording{false};
// Bumped by every startRecording, so a thread notices its buffer belongs to an old recording.
std::atomic<std::uint64_t> g_generation{0};
RecordingPlan g_plan;
std::mutex g_threadsMutex;
std::vector<std::unique_ptr<ThreadRecords>> g_threads;

ThreadRecords& threadRecords() {
    thread_local ThreadRecords* records = nullptr;
    thread_local std::uint64_t generation = 0;
    const std::uint64_t current = g_generation.load(std::memory_order_acquire);
    if (!records || generation != current) {
        std::lock_guard lock(g_threadsMutex);
        g_threads.push_back(std::make_unique<ThreadRecords>());
        records = g_threads.back().get();
        generation = current;
    }
    return *records;
}

void noteScene(ThreadRecords& records, RTCScene scene) {
    if (records.scene && records.scene != scene) records.severalScenes = true;
    records.scene = scene;
}

bool inKeptBlock(std::uint64_t index, std::size_t stride) { return (index / g_plan.blockSize) % stride == 0; }

}  // namespace

void requireEmbreeFunctions() {
    if (!g_realIntersect1 || !g_realIntersect1M || !g_realOccluded1)
        throw Error(
            "render_benchmark: dlsym(RTLD_NEXT) found no rtcIntersect1/rtcIntersect1M/rtcOccluded1 after the "
            "program's own: "
            "is the program linked to a shared libembree3?");
}

void startRecording(const RecordingPlan& plan) {
    std::lock_guard lock(g_threadsMutex);
    g_threads.clear();
    g_plan = plan;
    g_generation.fetch_add(1, std::memory_order_release);
    g_recording.store(true, std::memory_order_release);
}

RecordedRays stopRecording() {
    g_recording.store(false, std::memory_order_release);
    std::lock_guard lock(g_threadsMutex);
    RecordedRays out;
    for (const auto& t : g_threads) {
        if (t->severalScenes || (t->scene && out.scene && t->scene != out.scene))
            throw Error("render_benchmark: the recorded rays traced more than one Embree scene");
        if (t->scene) out.scene = t->scene;
        out.closestSeen += t->closestSeen;
        out.shadowSeen += t->shadowSeen;
        out.closest.insert(out.closest.end(), t->closest.begin(), t->closest.end());
        out.shadow.insert(out.shadow.end(), t->shadow.begin(), t->shadow.end());
    }
    g_threads.clear();
    return out;
}

void realIntersect1(RTCScene scene, RTCIntersectContext* context, RTCRayHit* rayHit) {
    g_realIntersect1(scene, context, rayHit);
}

void realOccluded1(RTCScene scene, RTCIntersectContext* context, RTCRay* ray) { g_realOccluded1(scene, context, ray); }

}  // namespace versor::bench

// The hooks. They replace libembree3's definitions for this program only (an executable's own
// definition wins over a shared library's); when not recording they cost one relaxed load and
// an indirect call, which the benchmark measures and prints.
RTC_API void rtcIntersect1(RTCScene scene, RTCIntersectContext* context, RTCRayHit* rayHit) {
    using namespace versor::bench;
    if (!g_recording.load(std::memory_order_relaxed)) {
        g_realIntersect1(scene, context, rayHit);
        return;
    }
    ThreadRecords& records = threadRecords();
    const bool keep = inKeptBlock(records.closestSeen++, g_plan.closestStride);
    const RTCRay input = rayHit->ray;
    g_realIntersect1(scene, context, rayHit);
    noteScene(records, scene);
    if (keep)
        records.closest.push_back(
            {input, context->flags, rayHit->ray.tfar, rayHit->hit.geomID, rayHit->hit.primID, rayHit->hit.instID[0]});
}

// The camera rays, which the renderer traces a pixel's bundle at a time as a coherent stream.
// Each ray of the stream is recorded as a closest ray of its own: the replay traces it alone
// through rtcIntersect1, the raw single-ray figure the renderer is compared with.
RTC_API void rtcIntersect1M(RTCScene scene, RTCIntersectContext* context, RTCRayHit* rayHits, unsigned count,
                            size_t byteStride) {
    using namespace versor::bench;
    if (!g_recording.load(std::memory_order_relaxed)) {
        g_realIntersect1M(scene, context, rayHits, count, byteStride);
        return;
    }
    ThreadRecords& records = threadRecords();
    const auto at = [&](unsigned i) {
        return reinterpret_cast<RTCRayHit*>(reinterpret_cast<char*>(rayHits) + std::size_t(i) * byteStride);
    };
    thread_local std::vector<RTCRay> inputs;
    inputs.resize(count);
    for (unsigned i = 0; i < count; ++i) inputs[i] = at(i)->ray;
    g_realIntersect1M(scene, context, rayHits, count, byteStride);
    noteScene(records, scene);
    for (unsigned i = 0; i < count; ++i) {
        if (!inKeptBlock(records.closestSeen++, g_plan.closestStride)) continue;
        const RTCRayHit& answer = *at(i);
        records.closest.push_back(
            {inputs[i], context->flags, answer.ray.tfar, answer.hit.geomID, answer.hit.primID, answer.hit.instID[0]});
    }
}

RTC_API void rtcOccluded1(RTCScene scene, RTCIntersectContext* context, RTCRay* ray) {
    using namespace versor::bench;
    if (!g_recording.load(std::memory_order_relaxed)) {
        g_realOccluded1(scene, context, ray);
        return;
    }
    ThreadRecords& records = threadRecords();
    const bool keep = inKeptBlock(records.shadowSeen++, g_plan.shadowStride);
    const RTCRay input = *ray;
    g_realOccluded1(scene, context, ray);
    noteScene(records, scene);
    if (keep) records.shadow.push_back({input, context->flags, ray->tfar < 0.0f});
}
