#include "renderer/render/scene_renderer.h"

#include "renderer/core/warnings.h"
#include "renderer/render/frame_output.h"
#include "renderer/render/render_world.h"

#include <fmt/format.h>

namespace versor {

Camera makeCamera(const Scene& scene) {
    return Camera(toMatrix(scene.camera.worldFromCamera), scene.camera.verticalFovDegrees, scene.output.width,
                  scene.output.height, scene.camera.lens);
}

FrameRenderOptions frameOptions(const Scene& scene) {
    FrameRenderOptions options;
    options.samplesPerPixel = scene.output.samplesPerPixel;
    options.seed = scene.render.seed;
    options.threads = scene.render.threads;
    options.pathTracer = {scene.render.maxDepth, scene.render.russianRouletteStartDepth};
    options.aovs = scene.output.aovs;
    return options;
}

std::optional<WrittenFrame> renderStill(const Scene& scene, const SceneRenderCallbacks& callbacks) {
    const RenderWorld world(scene);
    const Camera camera = makeCamera(scene);

    FrameRenderOptions options = frameOptions(scene);
    options.cancel = callbacks.cancel;
    options.progress = callbacks.progress;
    std::optional<RenderedFrame> frame = renderFrame(world, camera, options);
    if (!frame) return std::nullopt;

    const FrameStatistics& stats = frame->statistics;
    if (const std::size_t invalid = world.geometry().invalidRayCount(); invalid > 0)
        warn(fmt::format("{}: {} rays had a NaN or out-of-range origin or direction and were treated as misses",
                         scene.sourcePath, invalid));
    if (stats.nonFiniteSamples > 0)
        warn(fmt::format("{}: {} samples were not finite (NaN or infinity) and were left out", scene.sourcePath,
                         stats.nonFiniteSamples));

    FrameMetadata metadata;
    metadata.scenePath = scene.sourcePath;
    metadata.sceneHash = scene.sourceHash;
    metadata.samplesPerPixel = scene.output.samplesPerPixel;
    metadata.seed = scene.render.seed;
    metadata.embree = world.device().description();
    metadata.statistics = stats;
    writeFrame(scene.output.path, *frame, camera, scene.output, metadata);
    return WrittenFrame{scene.output.path, scene.output.preview ? previewPath(scene.output.path) : "", stats};
}

}  // namespace versor
