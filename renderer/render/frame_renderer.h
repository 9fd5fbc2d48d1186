// Renders one frame of a RenderWorld: every pixel's samples, in parallel tiles, into a Film.
// Designed to be called once per frame of a sequence with the world already placed for it.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>

#include "renderer/film/adaptive_settings.h"
#include "renderer/film/film.h"
#include "renderer/integrator/camera.h"
#include "renderer/integrator/path_tracer.h"
#include "renderer/render/render_world.h"

namespace versor {

class MotionVectors;

struct FrameRenderOptions {
    /// Samples per pixel; with adaptive sampling, the most a pixel takes.
    int samplesPerPixel = 16;
    /// Adaptive sampling (off by default): pixels stop in rounds (renderer/render/sampling_rounds.h)
    /// once they converge, and the film gets the spp channel.
    AdaptiveSettings adaptive;
    /// A time limit in seconds (0: none). The frame is then rendered in the rounds of adaptive
    /// sampling (renderer/render/sampling_rounds.h) whether or not a threshold is set, and a round
    /// that would end past the limit (at the pace of the rounds so far) is not started; the first
    /// always is. The frame is then the one of its last round's count as samplesPerPixel
    /// (FrameStatistics::samplesPerPixel), bit for bit, which its header records.
    double timeLimitSeconds = 0;
    /// The seed every random number of this frame derives from, with the pixel and sample.
    std::uint64_t seed = 0;
    /// The frame number, also part of every random number's key.
    std::int32_t frame = 0;
    /// Worker threads; 0 means all. The image does not depend on it.
    int threads = 0;
    PathTracerSettings pathTracer;
    FilmOptions aovs;
    /// The frame's motion vectors, which the motion AOV (aovs.motion) needs and nothing else
    /// reads; must outlive the render.
    const MotionVectors* motionVectors = nullptr;
    /// Motion blur: every camera sample draws a shutter time in [0, 1) from its own sampler slot
    /// (kTimeSlot), at which the camera ray and every ray of its path are traced. Off, every ray
    /// is at time 0 (shutter open) and no time is drawn. Set it when the world or the camera was
    /// given motion steps for this frame.
    bool motionBlur = false;
    /// Set from any thread to stop; the frame is then abandoned.
    const std::atomic<bool>* cancel = nullptr;
    /// Called with (tiles done, tiles in all) as tiles finish; calls are serialized. An adaptive
    /// frame counts every round's tiles, and jumps to the end when every pixel has converged.
    std::function<void(int, int)> progress;
};

struct FrameStatistics {
    double renderSeconds = 0;
    /// Camera samples taken, dropped ones included.
    std::uint64_t samples = 0;
    RayCounts rays;
    /// The samples per pixel the frame is the render of: FrameRenderOptions::samplesPerPixel, or
    /// fewer when the time limit stopped it (then timeLimited).
    int samplesPerPixel = 0;
    bool timeLimited = false;
    /// Samples dropped because a path returned NaN or infinity (a bug, reported as a warning).
    std::uint64_t nonFiniteSamples = 0;
    int threads = 0;
};

struct RenderedFrame {
    Film film;
    FrameStatistics statistics;
};

/// Tiles are this many pixels square: small enough to balance two to a few dozen cores, large
/// enough that per-tile overhead vanishes.
inline constexpr int kTileSize = 16;

/// The sampler slots the frame renderer draws from before the path's (kFirstPathSlot): the
/// position in the pixel, the lens, and the shutter time. Fixed, so that turning motion blur
/// on or off never shifts another dimension.
inline constexpr std::uint32_t kPixelSlot = 0;
inline constexpr std::uint32_t kLensSlot = 1;
inline constexpr std::uint32_t kTimeSlot = 2;
static_assert(kTimeSlot < kFirstPathSlot, "the path's slots must not overlap the camera sample's");

/// Renders the frame seen by `camera` (whose size is the image size); nothing if cancelled.
/// Throws versor::Error for the motion AOV without motion vectors.
std::optional<RenderedFrame> renderFrame(const RenderWorld& world, const Camera& camera,
                                         const FrameRenderOptions& options);

}  // namespace versor
