// What every frame of a scene shares between the frame loop and the tools: the camera the scene
// describes and its sampling settings as renderFrame options.
#pragma once

#include <optional>

#include "renderer/integrator/camera.h"
#include "renderer/render/frame_renderer.h"
#include "renderer/scene/scene.h"

namespace versor {

/// The scene's camera at `frame` (its first frame by default), at the output resolution.
Camera makeCamera(const Scene& scene, std::optional<double> frame = std::nullopt);

/// The scene's sampling, path and AOV settings as options for renderFrame (the first frame's
/// noise, no callbacks).
FrameRenderOptions frameOptions(const Scene& scene);

/// Throws versor::Error when the scene asks for denoised frames with fewer than
/// kMinDenoiseSamplesPerPixel samples per pixel (its spp, or adaptive sampling's minimum), or
/// for temporally denoised frames that are pictures (the pass reads EXR frames back).
void checkDenoiseSettings(const Scene& scene);

}  // namespace versor
