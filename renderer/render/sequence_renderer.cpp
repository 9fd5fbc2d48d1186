#include "renderer/render/sequence_renderer.h"

#include <chrono>
#include <optional>

#include <fmt/format.h>

#include "renderer/core/warnings.h"
#include "renderer/render/frame_output.h"
#include "renderer/render/frame_poses.h"
#include "renderer/render/render_key.h"
#include "renderer/render/render_world.h"
#include "renderer/render/scene_renderer.h"
#include "renderer/sequence/frame_resume.h"
#include "renderer/sequence/output_pattern.h"

namespace versor {

namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Moves every object to where it is at `frame`; returns the camera there.
Camera placeFrame(RenderWorld& world, const Scene& scene, std::int32_t frame) {
    const FramePoses poses = posesAt(scene, frame);
    std::vector<Mat4> matrices;
    matrices.reserve(poses.objects.size());
    for (const Pose& pose : poses.objects) matrices.push_back(pose.matrix);
    world.setObjectTransforms(matrices);
    return makeCamera(scene, frame);
}

void reportProblems(const Scene& scene, const RenderWorld& world, std::size_t& invalidSoFar, std::int32_t frame,
                    const FrameStatistics& stats) {
    const std::string where = scene.animation.animated ? fmt::format("{} frame {}", scene.sourcePath, frame) : scene.sourcePath;
    if (const std::size_t invalid = world.geometry().invalidRayCount(); invalid > invalidSoFar) {
        warn(fmt::format("{}: {} rays had a NaN or out-of-range origin or direction and were treated as misses", where,
                         invalid - invalidSoFar));
        invalidSoFar = invalid;
    }
    if (stats.nonFiniteSamples > 0)
        warn(fmt::format("{}: {} samples were not finite (NaN or infinity) and were left out", where, stats.nonFiniteSamples));
}

}  // namespace

std::string frameOutputPath(const Scene& scene, std::int32_t frame, const std::string& origin) {
    if (!scene.animation.animated) return scene.output.path;
    return OutputPattern::parse(withDefaultFramePlaceholder(scene.output.path, 4, origin), origin).framePath(frame);
}

std::vector<std::int32_t> selectedFrames(const Scene& scene, const SequenceOptions& options) {
    if (!options.frames.empty()) return options.frames;
    std::vector<std::int32_t> frames;
    for (std::int32_t f = scene.animation.firstFrame; f <= scene.animation.lastFrame; ++f) frames.push_back(f);
    return frames;
}

SequenceResult renderSequence(const Scene& scene, const SequenceOptions& options, const SequenceCallbacks& callbacks) {
    const std::vector<std::int32_t> frames = selectedFrames(scene, options);
    // Every path is checked before the first frame renders: a bad pattern fails at once.
    std::vector<std::string> paths;
    for (const std::int32_t frame : frames) paths.push_back(frameOutputPath(scene, frame, options.outputOrigin));

    // Built on the first frame that needs rendering, so a resumed, complete sequence costs no
    // BVH builds.
    std::optional<RenderWorld> world;
    std::size_t invalidRays = 0;
    SequenceResult result;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const std::int32_t frame = frames[i];
        if (callbacks.cancel && callbacks.cancel->load()) {
            result.cancelled = true;
            break;
        }
        if (callbacks.frameStarted) callbacks.frameStarted(frame, i, frames.size());
        FrameOutcome outcome;
        outcome.frame = frame;
        outcome.exrPath = paths[i];
        outcome.previewPath = scene.output.preview ? previewPath(paths[i]) : "";
        const std::string key = renderKey(scene, frame);
        if (options.resume && inspectExistingFrame(paths[i], key).isComplete()) {
            outcome.skipped = true;
        } else {
            if (!world) world.emplace(scene);
            const auto updateStart = std::chrono::steady_clock::now();
            const Camera camera = placeFrame(*world, scene, frame);
            outcome.updateSeconds = secondsSince(updateStart);

            FrameRenderOptions frameOptionsForFrame = frameOptions(scene);
            // Each frame's own noise unless frozen (then every frame shares the first's).
            frameOptionsForFrame.frame = scene.render.frozenNoise ? scene.animation.firstFrame : frame;
            frameOptionsForFrame.cancel = callbacks.cancel;
            frameOptionsForFrame.progress = callbacks.tileProgress;
            std::optional<RenderedFrame> rendered = renderFrame(*world, camera, frameOptionsForFrame);
            if (!rendered) {
                result.cancelled = true;
                break;
            }
            outcome.statistics = rendered->statistics;
            reportProblems(scene, *world, invalidRays, frame, outcome.statistics);

            FrameMetadata metadata;
            metadata.scenePath = scene.sourcePath;
            metadata.sceneHash = scene.sourceHash;
            metadata.renderKey = key;
            metadata.frame = frame;
            metadata.time = scene.animation.timeOf(frame);
            metadata.samplesPerPixel = scene.output.samplesPerPixel;
            metadata.seed = scene.render.seed;
            metadata.embree = world->device().description();
            metadata.statistics = outcome.statistics;
            writeFrame(paths[i], *rendered, camera, scene.output, metadata);
        }
        result.frames.push_back(outcome);
        if (callbacks.frameFinished) callbacks.frameFinished(result.frames.back(), i, frames.size());
    }
    if (world) result.meshBuilds = world->geometry().prototypeBuildCount();
    return result;
}

}  // namespace versor
