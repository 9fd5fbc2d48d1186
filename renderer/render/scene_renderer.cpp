#include "renderer/render/scene_renderer.h"

namespace versor {

Camera makeCamera(const Scene& scene, std::optional<double> frame) {
    const TrsTransform pose = scene.camera.worldFromCamera.at(frame.value_or(scene.animation.firstFrame));
    return Camera(toMatrix(pose), scene.camera.verticalFovDegrees, scene.output.width, scene.output.height,
                  scene.camera.lens, scene.camera.orthographicHeight);
}

FrameRenderOptions frameOptions(const Scene& scene) {
    FrameRenderOptions options;
    options.samplesPerPixel = scene.output.samplesPerPixel;
    options.adaptive = scene.output.adaptive;
    options.seed = scene.render.seed;
    options.frame = scene.animation.firstFrame;
    options.threads = scene.render.threads;
    options.timeLimitSeconds = scene.render.timeLimitSeconds;
    options.pathTracer = {scene.render.maxDepth, scene.render.russianRouletteStartDepth};
    options.aovs = scene.output.aovs;
    return options;
}

}  // namespace versor
