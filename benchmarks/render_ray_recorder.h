// Records the rays the renderer really traces, at the one place they all pass: Embree's
// rtcIntersect1, rtcIntersect1M (the camera rays, a pixel's bundle per call) and rtcOccluded1.
// This benchmark program defines these functions itself, so the
// renderer's calls (renderer/geometry/instanced_scene.cpp) link to these definitions, which
// copy the ray when recording is on and then forward to libembree3's own functions, found with
// dlsym(RTLD_NEXT). Nothing in the renderer changes, and the recorded rays are bit for bit what
// Embree was given, with what it answered, so a replay can be checked against the render.
//
// Raw rtc* calls outside renderer/geometry/ are acceptable only inside this benchmark program:
// it measures Embree itself, which is what the rest of the code must never depend on.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <embree3/rtcore.h>

namespace versor::bench {

/// One rtcIntersect1 call as the renderer made it, or one ray of an rtcIntersect1M stream, and
/// Embree's answer.
struct ClosestRayRecord {
    RTCRay ray;                 ///< The ray as passed in (tfar is the caller's limit).
    unsigned contextFlags = 0;  ///< RTCIntersectContext::flags of the call.
    float hitT = 0;             ///< tfar after the call: the hit distance, or the limit on a miss.
    unsigned geomId = 0, primId = 0, instId = 0;
};

/// One rtcOccluded1 call as the renderer made it, and Embree's answer.
struct ShadowRayRecord {
    RTCRay ray;
    unsigned contextFlags = 0;
    bool occluded = false;
};

/// What one recording captured.
struct RecordedRays {
    /// The scene every recorded call traced (all must agree), or nullptr if nothing was recorded.
    RTCScene scene = nullptr;
    /// Each thread's records concatenated, in the order that thread traced them.
    std::vector<ClosestRayRecord> closest;
    std::vector<ShadowRayRecord> shadow;
    /// Calls seen while recording (recorded or skipped).
    std::uint64_t closestSeen = 0, shadowSeen = 0;
};

/// How to sample the calls: each thread keeps every stride-th block of `blockSize` consecutive
/// calls (per kind), so the rays of a block keep the coherence they had in the render.
struct RecordingPlan {
    std::size_t blockSize = 4096;
    std::size_t closestStride = 1;
    std::size_t shadowStride = 1;
};

/// Throws versor::Error unless libembree3's own rtcIntersect1, rtcIntersect1M and rtcOccluded1
/// were found.
void requireEmbreeFunctions();

/// Starts recording on every thread. Not reentrant: one recording at a time, started and
/// stopped while no rays are being traced.
void startRecording(const RecordingPlan& plan);

/// Stops recording and returns what was recorded. Throws versor::Error if the calls traced more
/// than one scene (the replay would not know which to use).
RecordedRays stopRecording();

/// libembree3's own rtcIntersect1, bypassing the recording hook.
void realIntersect1(RTCScene scene, RTCIntersectContext* context, RTCRayHit* rayHit);
/// libembree3's own rtcOccluded1, bypassing the recording hook.
void realOccluded1(RTCScene scene, RTCIntersectContext* context, RTCRay* ray);

}  // namespace versor::bench
