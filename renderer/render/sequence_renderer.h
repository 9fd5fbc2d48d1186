// Rendering the frames of a scene: the world is built once (every mesh's BVH once for the whole
// sequence), then for each frame the animation is evaluated, the instances are moved (a
// top-level commit), the frame is path-traced and written to its own file of the sequence.
// A still scene is the one-frame case, written to the plain output path.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "renderer/render/frame_renderer.h"
#include "renderer/scene/scene.h"
#include "renderer/sequence/stale_temporaries.h"

namespace versor {

struct SequenceOptions {
    /// The frames to render, in order; empty means every frame of the animation (the one frame of
    /// a still).
    std::vector<std::int32_t> frames;
    /// Skip frames whose file is already complete and was written for these same settings.
    bool resume = false;
    /// Where scene.output.path came from, for messages ("shot.json: /output/path", "--output").
    std::string outputOrigin = "output path";
    /// What a relative output path was resolved against, added to the error for an output that
    /// may not be written ("relative to the current folder"); empty for nothing.
    std::string outputBasis;
    /// Commit each frame's file (its fsync, rename and the folder's fsync: waits on the disk,
    /// or on a file server) on a background thread while the next frame renders. A frame is
    /// still reported (frameFinished) only once it is on disk under its name, so frameFinished
    /// of a frame comes after frameStarted (and the claim) of the next one; frameFinished
    /// calls stay in frame order. Off: each frame is committed before the next one starts.
    bool overlapFrameWrites = false;
    /// Before the first frame, the temporaries a killed run left for the sequence's frames and
    /// previews are removed when their writer is gone (renderer/sequence/stale_temporaries.h);
    /// an untouched one counts as a dead writer's after this long. A batch passes its claim
    /// timeout.
    std::chrono::milliseconds staleTemporaryAge = kDefaultStaleTemporaryAge;
    /// The frames the temporal pass (DenoiseMode::Temporal) covers, once all are on disk; empty
    /// for the selected ones. A batch shard that renders part of a job's frames names all of
    /// them, so that the last shard to finish denoises the whole sequence as one render would.
    std::vector<std::int32_t> temporalFrames;
};

/// What a SequenceCallbacks::claim callback decides for a frame.
enum class ClaimDecision {
    /// This worker renders the frame.
    Render,
    /// The frame is already complete (e.g. another worker just finished it): skip it as
    /// --resume does.
    AlreadyComplete,
    /// Another worker is rendering it: leave it.
    LeftToOther,
};

/// What happened to one frame.
struct FrameOutcome {
    std::int32_t frame = 0;
    std::string exrPath;
    /// Empty unless the scene asked for a preview.
    std::string previewPath;
    /// Skipped by --resume, or found complete by the claim callback (nothing rendered;
    /// `statistics` is empty).
    bool skipped = false;
    /// Left to another worker by the claim callback (nothing rendered; `statistics` is empty).
    bool leftToOther = false;
    FrameStatistics statistics;
    /// Seconds spent evaluating the animation and updating the Embree scene for this frame
    /// (interpolation, instance transforms, top-level commit).
    double updateSeconds = 0;
};

struct SequenceCallbacks {
    /// Before frame `index` (0-based) of `count` starts (or is checked for --resume).
    std::function<void(std::int32_t frame, std::size_t index, std::size_t count)> frameStarted;
    /// Tiles done and in all, within the frame being rendered.
    std::function<void(int, int)> tileProgress;
    /// For each frame that is to be rendered, after the --resume check and before anything is
    /// rendered (or the world built): whether this worker renders it. Called with the frame, its
    /// output path and its render key (render_key.h). Unset: every such frame is rendered. A
    /// versor::Error it throws stops the sequence as a failed write does.
    std::function<ClaimDecision(std::int32_t frame, const std::string& exrPath, const std::string& renderKey)> claim;
    /// After a frame is written (on disk under its name), skipped or left to another worker.
    std::function<void(const FrameOutcome&, std::size_t index, std::size_t count)> frameFinished;
    /// After the temporal pass (DenoiseMode::Temporal) wrote frame `index` of `count` again, at
    /// `path`, in `seconds`.
    std::function<void(const std::string& path, std::size_t index, std::size_t count, double seconds)>
        frameDenoisedAgain;
    /// Set from any thread (e.g. on Ctrl-C) to stop; the frame in progress is abandoned and
    /// nothing is written for it, frames already written stay.
    const std::atomic<bool>* cancel = nullptr;
};

struct SequenceResult {
    /// The frames finished, in order (written, skipped or left to another worker).
    std::vector<FrameOutcome> frames;
    /// True when cancelled before every frame was done.
    bool cancelled = false;
    /// Frames the temporal pass wrote again (DenoiseMode::Temporal): every selected one, once all
    /// are on disk; 0 when a frame was left to another worker that is still rendering it (the
    /// last worker to finish runs the pass; see renderSequence).
    std::size_t denoisedAgain = 0;
    /// The temporal pass was left to the worker that renders the last frames.
    bool temporalPassLeftToOther = false;
    /// Mesh BVHs built over the whole sequence: one per distinct mesh, however many frames
    /// (0 when every frame was skipped). Each frame rebuilds only the top level over them.
    std::size_t meshBuilds = 0;
};

/// What rendering one frame of a sequence costs, measured by probeFrame().
struct FrameProbe {
    /// Building the world (every mesh's BVH): once per renderSequence() call.
    double worldSeconds = 0;
    /// Placing the frame (animation, instance transforms, top-level commit): once per frame.
    double placeSeconds = 0;
    /// The path tracing: its time, samples and rays.
    FrameStatistics statistics;
};

/// Renders frame `frame` of `scene` as renderSequence() does (the world built, the frame placed
/// and path-traced with the same options) and times each part; writes nothing, so that a probe
/// of a reduced copy of the scene estimates the real render without touching its outputs.
/// nullopt when cancelled. Throws versor::Error as renderSequence() does.
std::optional<FrameProbe> probeFrame(const Scene& scene, std::int32_t frame, const std::atomic<bool>* cancel = nullptr);

/// The file frame `frame` of `scene` is written to: the plain output path for a still, else the
/// output pattern's path for the frame (a pattern without '#' or %d gets ".####" before its
/// extension). Throws SequenceError for an invalid pattern, naming `origin`.
std::string frameOutputPath(const Scene& scene, std::int32_t frame, const std::string& origin = "output path");

/// Whether --resume skips frame `frame` of `scene` because its file `exrPath` is complete and was
/// written for these same settings (inspectExistingFrame() with renderKey(), frame_resume.h):
/// the one rule of renderSequence(), `versor batch --dry-run --resume` and `versor farm status`.
bool frameAlreadyComplete(const Scene& scene, std::int32_t frame, const std::string& exrPath);

/// The basis of a scene file's own output path, for SequenceOptions::outputBasis: "relative to
/// the scene file shot.json, or renders/ in the current folder when it has no /output/path".
std::string sceneOutputBasis(const std::string& scenePath);

/// The frames `options` selects: its list, or all of the animation.
std::vector<std::int32_t> selectedFrames(const Scene& scene, const SequenceOptions& options);

/// Renders and writes the selected frames. Throws versor::Error (IoError, EmbreeError,
/// SequenceError) for a failure that stops the sequence; frames written before it stay.
/// With DenoiseMode::Temporal, each frame is denoised by itself as it is written, then, once
/// every selected frame is on disk (complete for these settings), all are denoised again each
/// with its neighbours (renderer/denoise/sequence_denoiser.h) and rewritten, previews too.
/// Workers of a batch that share the frames each check that after their last frame: the last
/// to finish finds them all and runs the pass (two that finish together both run it and write
/// the same bits). Before
/// anything renders, every frame's path and preview path is checked (checkOutputTarget,
/// core/output_target.h): one that may not be replaced throws IoError naming it.
SequenceResult renderSequence(const Scene& scene, const SequenceOptions& options,
                              const SequenceCallbacks& callbacks = {});

}  // namespace versor
