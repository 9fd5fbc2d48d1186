// Helpers for tests that render small scenes: load a scene from JSON text and render its frame
// into an Image without writing files.
#pragma once

#include <string>

#include "renderer/image/image.h"
#include "renderer/render/frame_renderer.h"
#include "renderer/render/render_world.h"
#include "renderer/render/scene_renderer.h"
#include "renderer/scene/scene_loader.h"

namespace versor::test {

inline Scene sceneFromJson(const std::string& json) {
    return loadSceneFromString(json, "test.json", std::string(VERSOR_SOURCE_DIR) + "/tests/data/render");
}

/// The frame of `scene`, rendered with `threads` workers.
inline Image renderImage(const Scene& scene, int threads = 0) {
    const RenderWorld world(scene);
    FrameRenderOptions options = frameOptions(scene);
    options.threads = threads;
    return renderFrame(world, makeCamera(scene), options)->film.toImage();
}

}  // namespace versor::test
