#include "renderer/render/scene_renderer.h"

#include <fmt/format.h>

#include "renderer/core/error.h"
#include "renderer/image/display_image_file.h"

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
    options.aovs = filmOptionsOf(scene.output);
    return options;
}

void checkDenoiseSettings(const Scene& scene) {
    const OutputSettings& output = scene.output;
    if (output.denoise == DenoiseMode::Off) return;
    const int fewest =
        output.adaptive.enabled() ? output.adaptive.minSamples(output.samplesPerPixel) : output.samplesPerPixel;
    if (fewest < kMinDenoiseSamplesPerPixel)
        throw Error(fmt::format(
            "denoising needs at least {} samples in every pixel (two in each of the halves it "
            "compares); the frames take {}{}",
            kMinDenoiseSamplesPerPixel, fewest, output.adaptive.enabled() ? " (min_spp, --min-spp)" : " (spp, --spp)"));
    if (output.denoise == DenoiseMode::Temporal && displayFileFormatOf(output.path))
        throw Error(
            fmt::format("denoising with the neighbouring frames (\"denoise\": \"temporal\", --denoise-temporal) "
                        "reads the frames back from their EXR files, and {} is a picture; write EXR "
                        "frames (and \"preview\": true for pictures beside them)",
                        output.path));
}

}  // namespace versor
