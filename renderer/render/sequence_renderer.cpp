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

// The shutter of `frame` as motion steps of `transform` (two equal steps when it is constant,
// which places it sharp without sampling its motion).
std::vector<TrsTransform> shutterSteps(const AnimatedTransform& transform, double frame, const ShutterSettings& shutter) {
    if (transform.isConstant()) return {transform.at(frame), transform.at(frame)};
    return motionSteps(transform, frame + shutter.open, frame + shutter.close);
}

// Moves every object to where it is at `frame` (over its shutter, when the shutter is open);
// returns the camera there. Sets `motion` when anything moves during the shutter.
Camera placeFrame(RenderWorld& world, const Scene& scene, std::int32_t frame, bool& motion) {
    const ShutterSettings& shutter = scene.animation.shutter;
    Camera camera = makeCamera(scene, frame);
    if (!shutter.isOpen()) {
        const FramePoses poses = posesAt(scene, frame);
        std::vector<TrsTransform> parts;
        parts.reserve(poses.objects.size());
        for (const Pose& pose : poses.objects) parts.push_back(pose.parts);
        world.setObjectTransforms(parts);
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
        const ClaimDecision decision = options.resume && inspectExistingFrame(paths[i], key).isComplete()
                                           ? ClaimDecision::AlreadyComplete
                                       : callbacks.claim ? callbacks.claim(frame, paths[i], key)
                                                         : ClaimDecision::Render;
        if (decision == ClaimDecision::AlreadyComplete) {
            outcome.skipped = true;
        } else if (decision == ClaimDecision::LeftToOther) {
            outcome.leftToOther = true;
        } else {
            if (!world) world.emplace(scene);
            const auto updateStart = std::chrono::steady_clock::now();
            bool motion = false;
            const Camera camera = placeFrame(*world, scene, frame, motion);
            outcome.updateSeconds = secondsSince(updateStart);

            FrameRenderOptions frameOptionsForFrame = frameOptions(scene);
            // Each frame's own noise unless frozen (then every frame shares the first's).
            frameOptionsForFrame.frame = scene.render.frozenNoise ? scene.animation.firstFrame : frame;
            frameOptionsForFrame.cancel = callbacks.cancel;
            frameOptionsForFrame.progress = callbacks.tileProgress;
            frameOptionsForFrame.motionBlur = motion;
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
