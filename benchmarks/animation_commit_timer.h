// Times the Embree commits the renderer makes, where they all pass: rtcCommitGeometry and
// rtcCommitScene. Like render_ray_recorder.h, this program defines both functions itself, so the
// renderer's calls (renderer/geometry/) link to these definitions, which time the call and
// forward to libembree3's own (found with dlsym(RTLD_NEXT)). The renderer is untouched, and the
// top-level commit of each frame is timed alone, inside the real frame loop.
//
// Raw rtc* calls outside renderer/geometry/ are acceptable only inside benchmark programs.
#pragma once

#include <cstddef>
#include <vector>

#include <embree3/rtcore.h>

namespace versor::bench {

/// One rtcCommitScene call, with the rtcCommitGeometry calls made since the previous one (the
/// instances it commits).
struct CommitRecord {
    RTCScene scene = nullptr;
    double sceneSeconds = 0;
    std::size_t geometryCommits = 0;
    double geometrySeconds = 0;
};

/// Throws versor::Error unless libembree3's own rtcCommitScene and rtcCommitGeometry were found.
void requireCommitFunctions();

/// Forgets every commit logged so far (and geometry commits not yet followed by a scene commit).
void clearCommitLog();

/// The scene commits logged since clearCommitLog(), in order. Commits may come from any thread.
std::vector<CommitRecord> commitLog();

/// libembree3's own rtcCommitScene, bypassing the log.
void realCommitScene(RTCScene scene);
/// libembree3's own rtcCommitGeometry, bypassing the log.
void realCommitGeometry(RTCGeometry geometry);

}  // namespace versor::bench
