#include "renderer/render/sequence_renderer.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <future>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "renderer/core/available_memory.h"
#include "renderer/core/command_line.h"
#include "renderer/core/error.h"
#include "renderer/core/output_target.h"
#include "renderer/core/seconds_since.h"
#include "renderer/core/warnings.h"
#include "renderer/denoise/sequence_denoiser.h"
#include "renderer/render/frame_memory.h"
#include "renderer/render/frame_output.h"
#include "renderer/render/frame_poses.h"
#include "renderer/render/motion_vectors.h"
#include "renderer/render/render_key.h"
#include "renderer/render/render_world.h"
#include "renderer/render/scene_renderer.h"
#include "renderer/sequence/frame_resume.h"
#include "renderer/sequence/output_pattern.h"

namespace versor {

namespace {

// The shutter of `frame` as motion steps of `transform` (two equal steps when it is constant,
// which places it sharp without sampling its motion).
std::vector<TrsTransform> shutterSteps(const AnimatedTransform& transform, double frame,
                                       const ShutterSettings& shutter) {
    if (transform.isConstant()) return {transform.at(frame), transform.at(frame)};
    return motionSteps(transform, frame + shutter.open, frame + shutter.close);
}

// Moves every object to where it is at `frame` (over its shutter, when the shutter is open);
// returns the camera there. Sets `motion` when anything moves during the shutter.
Camera placeFrame(RenderWorld& world, const Scene& scene, std::int32_t frame, bool& motion) {
    const ShutterSettings& shutter = scene.animation.shutter;
    Camera camera = makeCamera(scene, frame);
    if (!shutter.isOpen()) {
        world.setObjectTransforms(objectPartsAt(scene, frame));
        motion = false;
        return camera;
    }
    for (std::size_t i = 0; i < scene.objects.size(); ++i)
        world.setObjectMotion(i, shutterSteps(scene.objects[i].worldFromObject, frame, shutter));
    world.commit();
    motion = world.hasMotion();
    if (!scene.camera.worldFromCamera.isConstant()) {
        camera.setMotion(shutterSteps(scene.camera.worldFromCamera, frame, shutter));
        motion = true;
    }
    return camera;
}

void reportProblems(const Scene& scene, const RenderWorld& world, std::size_t& invalidSoFar, std::int32_t frame,
                    const FrameStatistics& stats) {
    const std::string where =
        scene.animation.animated ? fmt::format("{} frame {}", scene.sourcePath, frame) : scene.sourcePath;
    if (const std::size_t invalid = world.geometry().invalidRayCount(); invalid > invalidSoFar) {
        warn(fmt::format("{}: {} rays had a NaN or out-of-range origin or direction and were treated as misses", where,
                         invalid - invalidSoFar));
        invalidSoFar = invalid;
    }
    if (stats.nonFiniteSamples > 0)
        warn(fmt::format("{}: {} samples were not finite (NaN or infinity) and were left out", where,
                         stats.nonFiniteSamples));
}

// How frame `frame` of a sequence is path-traced.
FrameRenderOptions sequenceFrameOptions(const Scene& scene, std::int32_t frame, bool motion,
                                        const std::atomic<bool>* cancel) {
    FrameRenderOptions options = frameOptions(scene);
    // Each frame's own noise unless frozen (then every frame shares the first's).
    options.frame = scene.render.frozenNoise ? scene.animation.firstFrame : frame;
    options.cancel = cancel;
    options.motionBlur = motion;
    return options;
}

// The motion vectors of frame `frame` if the scene asks for the motion AOV.
std::optional<MotionVectors> motionVectorsFor(const Scene& scene, std::int32_t frame) {
    if (!filmOptionsOf(scene.output).motion) return std::nullopt;
    return MotionVectors(scene, frame);
}

}  // namespace

std::string frameOutputPath(const Scene& scene, std::int32_t frame, const std::string& origin) {
    if (!scene.animation.animated) return scene.output.path;
    return OutputPattern::parse(withDefaultFramePlaceholder(scene.output.path, 4, origin), origin).framePath(frame);
}

std::string sceneOutputBasis(const std::string& scenePath) {
    return fmt::format("relative to the scene file {}, or renders/ in the current folder when it has no /output/path",
                       scenePath);
}

bool frameAlreadyComplete(const Scene& scene, std::int32_t frame, const std::string& exrPath) {
    return inspectExistingFrame(exrPath, renderKey(scene, frame)).isComplete();
}

std::vector<std::int32_t> selectedFrames(const Scene& scene, const SequenceOptions& options) {
    if (!options.frames.empty()) return options.frames;
    std::vector<std::int32_t> frames;
    for (std::int32_t f = scene.animation.firstFrame; f <= scene.animation.lastFrame; ++f) frames.push_back(f);
    return frames;
}

namespace {

// A frame rendered and encoded whose file is being committed on a background thread.
struct PendingFrame {
    FrameOutcome outcome;
    std::size_t index = 0;
    std::future<void> committed;
};

// One renderSequence call: the frames in order, each claimed, rendered, written and reported.
class SequenceRun {
public:
    SequenceRun(const Scene& scene, const SequenceOptions& options, const SequenceCallbacks& callbacks)
        : m_scene(scene), m_options(options), m_callbacks(callbacks), m_frames(selectedFrames(scene, options)) {
        // Every path is checked before the first frame renders: a bad pattern, or a frame or
        // preview that would replace a device, a link or an input, fails at once, not after
        // the render time was spent (the writer checks again before its rename).
        for (const std::int32_t frame : m_frames) {
            m_paths.push_back(frameOutputPath(scene, frame, options.outputOrigin));
            checkTarget(m_paths.back());
            if (hasPreview(m_paths.back(), scene.output)) checkTarget(previewPath(m_paths.back()));
        }
    }

    SequenceResult run() {
        removeLeftoverTemporaries();
        try {
            for (std::size_t i = 0; i < m_frames.size() && !m_result.cancelled; ++i)
                m_result.cancelled = (m_callbacks.cancel && m_callbacks.cancel->load()) || !visit(i);
            finishPending();
            if (!m_result.cancelled && m_scene.output.denoise == DenoiseMode::Temporal) denoiseAgainWithNeighbours();
        } catch (...) {
            // The frame before the failure is on its way to disk: it is reported first, or its
            // own failure (the earlier one) is thrown instead.
            finishPending();
            throw;
        }
        if (m_world) m_result.meshBuilds = m_world->geometry().prototypeBuildCount();
        return std::move(m_result);
    }

private:
    // checkOutputTarget(), its error saying what a relative path was resolved against.
    void checkTarget(const std::string& path) const {
        try {
            checkOutputTarget(path);
        } catch (const IoError& e) {
            if (m_options.outputBasis.empty()) throw;
            throw IoError(e.path(), fmt::format("{} ({})", e.reason(), m_options.outputBasis));
        }
    }

    // Frame i: checked, claimed, rendered and written (or its commit started); false when
    // cancelled while it rendered.
    bool visit(std::size_t i) {
        const std::int32_t frame = m_frames[i];
        // A frame selected twice has one file: the first must be on disk before it is checked.
        if (m_pending && m_pending->outcome.exrPath == m_paths[i]) finishPending();
        if (m_callbacks.frameStarted) m_callbacks.frameStarted(frame, i, m_frames.size());
        FrameOutcome outcome;
        outcome.frame = frame;
        outcome.exrPath = m_paths[i];
        outcome.previewPath = hasPreview(m_paths[i], m_scene.output) ? previewPath(m_paths[i]) : "";
        const std::string key = renderKey(m_scene, frame);
        const bool complete = m_options.resume && frameAlreadyComplete(m_scene, frame, m_paths[i]);
        if (!complete) checkMemoryOnce();  // before the claim, which makes the frame's folder
        const ClaimDecision decision = complete            ? ClaimDecision::AlreadyComplete
                                       : m_callbacks.claim ? m_callbacks.claim(frame, m_paths[i], key)
                                                           : ClaimDecision::Render;
        if (decision != ClaimDecision::Render) {
            outcome.skipped = decision == ClaimDecision::AlreadyComplete;
            outcome.leftToOther = decision == ClaimDecision::LeftToOther;
            finishPending();  // frames are reported in order
            finish(std::move(outcome), i);
            return true;
        }
        std::unique_ptr<AtomicFile> file = renderAndEncode(i, key, outcome);
        if (!file) return false;
        // The previous frame's commit ran while this one rendered and was encoded.
        finishPending();
        if (!m_options.overlapFrameWrites) {
            file->commit();
            finish(std::move(outcome), i);
            return true;
        }
        // The commit waits on the disk (fsync of the file, rename, fsync of the folder: milliseconds,
        // benchmarks/README.md; a server round trip on a shared file system), so it runs beside
        // the next frame's render. The frame is reported only after it, so a frame reported done
        // is on disk under its name and survives a crash; the folder's fsync stays per frame for
        // that.
        m_pending =
            PendingFrame{std::move(outcome), i,
                         std::async(std::launch::async, [committing = std::move(file)] { committing->commit(); })};
        return true;
    }

    // The temporal pass over its frames, in frame order, once all are on disk.
    void denoiseAgainWithNeighbours() {
        std::vector<std::int32_t> frames = m_options.temporalFrames.empty() ? m_frames : m_options.temporalFrames;
        std::sort(frames.begin(), frames.end());
        frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
        std::vector<std::string> paths;
        for (const std::int32_t frame : frames) {
            const std::string path = frameOutputPath(m_scene, frame, m_options.outputOrigin);
            if (!frameAlreadyComplete(m_scene, frame, path)) {
                m_result.temporalPassLeftToOther = true;
                return;
            }
            paths.push_back(path);
        }
        DenoiseSettings settings;
        settings.threads = m_scene.render.threads;
        SequenceDenoiseCallbacks callbacks;
        callbacks.cancelled = [&] { return m_callbacks.cancel && m_callbacks.cancel->load(); };
        callbacks.frameDone = [&](const SequenceDenoisedFrame& done, std::size_t count) {
            writePreviewIfAsked(done.path, *done.written, m_scene.output);
            ++m_result.denoisedAgain;
            if (m_callbacks.frameDenoisedAgain)
                m_callbacks.frameDenoisedAgain(done.path, done.index, count, done.seconds);
        };
        if (!denoiseSequenceFiles(paths, paths, settings, callbacks)) m_result.cancelled = true;
    }

    // Before the first frame that may render allocates anything large (the world, then the
    // film and image of each frame): a frame that cannot fit is an error, not a bad_alloc.
    void checkMemoryOnce() {
        if (m_memoryChecked) return;
        checkDenoiseSettings(m_scene);
        if (const std::optional<std::uint64_t> available = availableMemoryBytes())
            checkFrameMemory(m_scene.output, *available);
        m_memoryChecked = true;
    }

    // Renders frame i and writes it under its temporary name; null when cancelled.
    std::unique_ptr<AtomicFile> renderAndEncode(std::size_t i, const std::string& key, FrameOutcome& outcome) {
        const std::int32_t frame = m_frames[i];
        // Built on the first frame that needs rendering, so a resumed, complete sequence costs
        // no BVH builds.
        if (!m_world) m_world.emplace(m_scene);
        const auto updateStart = std::chrono::steady_clock::now();
        bool motion = false;
        const Camera camera = placeFrame(*m_world, m_scene, frame, motion);
        outcome.updateSeconds = secondsSince(updateStart);

        FrameRenderOptions frameOptionsForFrame = sequenceFrameOptions(m_scene, frame, motion, m_callbacks.cancel);
        frameOptionsForFrame.progress = m_callbacks.tileProgress;
        const std::optional<MotionVectors> motionVectors = motionVectorsFor(m_scene, frame);
        if (motionVectors) frameOptionsForFrame.motionVectors = &*motionVectors;
        const std::optional<RenderedFrame> rendered = renderFrame(*m_world, camera, frameOptionsForFrame);
        if (!rendered) return nullptr;
        outcome.statistics = rendered->statistics;
        reportProblems(m_scene, *m_world, m_invalidRays, frame, outcome.statistics);

        FrameMetadata metadata;
        metadata.scenePath = m_scene.sourcePath;
        metadata.sceneHash = m_scene.sourceHash;
        metadata.renderKey = key;
        metadata.frame = frame;
        metadata.time = m_scene.animation.timeOf(frame);
        // The frame is the render of this many, fewer when the time limit stopped it.
        metadata.samplesPerPixel = outcome.statistics.samplesPerPixel;
        metadata.adaptive = m_scene.output.adaptive;
        metadata.timeLimitSeconds = m_scene.render.timeLimitSeconds;
        metadata.seed = m_scene.render.seed;
        metadata.maxDepth = m_scene.render.maxDepth;
        metadata.width = m_scene.output.width;
        metadata.height = m_scene.output.height;
        metadata.commandLine = recordedCommandLine();
        metadata.embree = m_world->device().description();
        for (const SceneObject& object : m_scene.objects) metadata.objectNames.push_back(object.name);
        metadata.statistics = outcome.statistics;
        return writeFrameUncommitted(m_paths[i], *rendered, camera, m_scene.output, metadata);
    }

    // What a killed run left for this sequence's files (renderer/sequence/stale_temporaries.h).
    // A still whose file name holds '#' or '%' is not a pattern, and its leftovers are not
    // matched (they stay, harmless: hidden and never taken for a frame).
    void removeLeftoverTemporaries() const {
        const std::string& path = m_scene.output.path;
        std::optional<OutputPattern> frames;
        if (m_scene.animation.animated)
            frames = OutputPattern::parse(withDefaultFramePlaceholder(path, 4, m_options.outputOrigin),
                                          m_options.outputOrigin);
        else if (std::filesystem::path(path).filename().string().find_first_of("#%") == std::string::npos)
            frames = OutputPattern::parse(path, m_options.outputOrigin);
        if (!frames) return;
        removeStaleTemporaries(*frames, m_options.staleTemporaryAge);
        if (hasPreview(frames->text(), m_scene.output))
            removeStaleTemporaries(OutputPattern::parse(previewPath(frames->text()), m_options.outputOrigin),
                                   m_options.staleTemporaryAge);
    }

    void finish(FrameOutcome outcome, std::size_t index) {
        m_result.frames.push_back(std::move(outcome));
        if (m_callbacks.frameFinished) m_callbacks.frameFinished(m_result.frames.back(), index, m_frames.size());
    }

    // Waits for the pending frame's commit and reports the frame; throws the commit's error.
    void finishPending() {
        if (!m_pending) return;
        PendingFrame pending = std::move(*m_pending);
        m_pending.reset();
        pending.committed.get();
        finish(std::move(pending.outcome), pending.index);
    }

    const Scene& m_scene;
    const SequenceOptions& m_options;
    const SequenceCallbacks& m_callbacks;
    const std::vector<std::int32_t> m_frames;
    std::vector<std::string> m_paths;
    std::optional<RenderWorld> m_world;
    bool m_memoryChecked = false;
    std::optional<PendingFrame> m_pending;
    std::size_t m_invalidRays = 0;
    SequenceResult m_result;
};

}  // namespace

SequenceResult renderSequence(const Scene& scene, const SequenceOptions& options, const SequenceCallbacks& callbacks) {
    return SequenceRun(scene, options, callbacks).run();
}

std::optional<FrameProbe> probeFrame(const Scene& scene, std::int32_t frame, const std::atomic<bool>* cancel) {
    FrameProbe probe;
    const auto worldStart = std::chrono::steady_clock::now();
    RenderWorld world(scene);
    probe.worldSeconds = secondsSince(worldStart);
    const auto placeStart = std::chrono::steady_clock::now();
    bool motion = false;
    const Camera camera = placeFrame(world, scene, frame, motion);
    probe.placeSeconds = secondsSince(placeStart);
    FrameRenderOptions options = sequenceFrameOptions(scene, frame, motion, cancel);
    const std::optional<MotionVectors> motionVectors = motionVectorsFor(scene, frame);
    if (motionVectors) options.motionVectors = &*motionVectors;
    const std::optional<RenderedFrame> rendered = renderFrame(world, camera, options);
    if (!rendered) return std::nullopt;
    probe.statistics = rendered->statistics;
    return probe;
}

}  // namespace versor
