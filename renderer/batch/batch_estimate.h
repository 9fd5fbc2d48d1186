// Estimating a batch's render time before it runs (`versor batch --dry-run --estimate`): each
// scene is loaded as the run loads it, and its first frame to render is rendered once at a
// reduced resolution (the whole view kept; then, for a small frame of many samples, fewer
// samples per pixel) with nothing written. The time is then scaled: the scene's load and world
// build once, each frame's placement and path tracing per frame, the tracing by the frame's
// samples over the probe's. What the probe leaves out (writing the EXR files, the per-pixel cost
// of a full-size film) and the machine's load make the error;
// benchmarks/batch_estimate_accuracy.sh measures it (README.md, "Batches").
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "renderer/scene/scene.h"

namespace versor {

/// The most samples a probe takes: a frame of more is probed with fewer samples per pixel, then
/// fewer pixels. About a second on a busy 2-core machine, a tenth of that on a workstation.
inline constexpr std::uint64_t kProbeMaxSamples = std::uint64_t(1) << 19;
/// The probe takes a sixteenth of a frame's samples, but never fewer than this (or the frame's
/// own): under it, starting the worker threads weighs in the time.
inline constexpr std::uint64_t kProbeMinSamples = std::uint64_t(1) << 16;

/// A probe is never narrower or lower than this (or the frame): its tiles (16 pixels square)
/// keep a few threads busy.
inline constexpr int kProbeMinSide = 64;

/// `output` reduced for a probe: width and height by one factor (down to kProbeMinSide), then
/// samples per pixel (down to 1), so that a frame takes about a sixteenth of its samples, clamped
/// to [kProbeMinSamples, kProbeMaxSamples] and never more than the frame's own.
OutputSettings probeOutput(const OutputSettings& output);

/// One job's estimate.
struct JobEstimate {
    /// The whole job: load, world build, and every frame.
    double seconds = 0;
    /// What the probe rendered, for the dry run's line: its size, samples and time.
    int probeWidth = 0, probeHeight = 0, probeSamplesPerPixel = 0;
    double probeSeconds = 0;
};

/// Estimates rendering `frameCount` frames of `scene` (loaded as loadPlannedScene() loads it, in
/// `loadSeconds`) in one run, probing frame `firstFrame` (one of them). nullopt when cancelled.
/// Throws versor::Error when the world cannot be built, as the run would.
std::optional<JobEstimate> estimateJob(Scene scene, double loadSeconds, std::int32_t firstFrame, std::size_t frameCount,
                                       const std::atomic<bool>* cancel = nullptr);

}  // namespace versor
