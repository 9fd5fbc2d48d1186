// Rendering a loaded scene to its output file: the camera from the scene, the world built once,
// the frame rendered and written with its metadata. The command line is a thin layer over this.
#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <string>

#include "renderer/integrator/camera.h"
#include "renderer/render/frame_renderer.h"
#include "renderer/scene/scene.h"

namespace versor {

struct SceneRenderCallbacks {
    /// Called with (tiles done, tiles in all) as tiles finish.
    std::function<void(int, int)> progress;
    /// Set from any thread (e.g. on Ctrl-C) to abandon the frame in progress.
    const std::atomic<bool>* cancel = nullptr;
};

struct WrittenFrame {
    std::string exrPath;
    /// Empty unless the scene asked for a preview.
    std::string previewPath;
    FrameStatistics statistics;
};

/// The camera the scene describes, at the scene's output resolution.
Camera makeCamera(const Scene& scene);

/// The scene's sampling, path and AOV settings as options for renderFrame (frame 0, no
/// callbacks).
FrameRenderOptions frameOptions(const Scene& scene);

/// Renders the scene's still frame and writes it to scene.output.path. Returns nothing when
/// cancelled (and writes nothing). Throws versor::Error (IoError, EmbreeError).
std::optional<WrittenFrame> renderStill(const Scene& scene, const SceneRenderCallbacks& callbacks = {});

}  // namespace versor
