#include "benchmarks/animation_commit_timer.h"

#include <dlfcn.h>

#include <chrono>
#include <mutex>

#include "renderer/core/error.h"

namespace versor::bench {

namespace {

using CommitSceneFn = void (*)(RTCScene);
using CommitGeometryFn = void (*)(RTCGeometry);

// The next definitions after this program's own, i.e. libembree3's (nullptr if none; reported by
// requireCommitFunctions). Looked up before main, so before any commit.
template <class Fn>
Fn nextDefinition(const char* name) {
    return reinterpret_cast<Fn>(dlsym(RTLD_NEXT, name));
}

const CommitSceneFn g_realCommitScene = nextDefinition<CommitSceneFn>("rtcCommitScene");
const CommitGeometryFn g_realCommitGeometry = nextDefinition<CommitGeometryFn>("rtcCommitGeometry");

std::mutex g_mutex;
std::vector<CommitRecord> g_log;
// Geometry commits since the last scene commit: they belong to the next one.
CommitRecord g_pending;

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

void requireCommitFunctions() {
    if (!g_realCommitScene || !g_realCommitGeometry)
        throw Error(
            "animation_benchmark: dlsym(RTLD_NEXT) found no rtcCommitScene/rtcCommitGeometry after the "
            "program's own: is the program linked to a shared libembree3?");
}

void clearCommitLog() {
    std::lock_guard lock(g_mutex);
    g_log.clear();
    g_pending = {};
}

std::vector<CommitRecord> commitLog() {
    std::lock_guard lock(g_mutex);
    return g_log;
}

void realCommitScene(RTCScene scene) { g_realCommitScene(scene); }

void realCommitGeometry(RTCGeometry geometry) { g_realCommitGeometry(geometry); }

}  // namespace versor::bench

// The hooks. They replace libembree3's definitions for this program only (an executable's own
// definition wins over a shared library's). The clock reads they add (about 50 ns a call) are
// counted in the times they log.
RTC_API void rtcCommitGeometry(RTCGeometry geometry) {
    using namespace versor::bench;
    const auto start = std::chrono::steady_clock::now();
    g_realCommitGeometry(geometry);
    const double seconds = secondsSince(start);
    std::lock_guard lock(g_mutex);
    ++g_pending.geometryCommits;
    g_pending.geometrySeconds += seconds;
}

RTC_API void rtcCommitScene(RTCScene scene) {
    using namespace versor::bench;
    const auto start = std::chrono::steady_clock::now();
    g_realCommitScene(scene);
    const double seconds = secondsSince(start);
    std::lock_guard lock(g_mutex);
    CommitRecord record = g_pending;
    record.scene = scene;
    record.sceneSeconds = seconds;
    g_log.push_back(record);
    g_pending = {};
}
