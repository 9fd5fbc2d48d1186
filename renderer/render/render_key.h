// The key that says whether a frame on disk is the one a render would write now: a hash of
// everything that decides its pixels and its file. `versor render --resume` skips a frame only
// when the key recorded in its header ("versor:renderKey") equals this.
#pragma once

#include <cstdint>
#include <string>

#include "renderer/scene/scene.h"

namespace versor {

/// The render key of `frame` of `scene` (after command-line overrides), as 16 hex digits. It
/// covers: Versor's version; the scene file's contents hash; the size and modification time of
/// every input file (Scene::inputFiles; rewriting a mesh or texture makes its frames stale);
/// resolution, samples per pixel, seed, frozen noise, max depth, Russian-roulette depth, AOVs,
/// pixel type, compression, preview (with its view and exposure); the shutter; and the frame. The thread count is not
/// part of it (it does not change the pixels), nor the git revision (a rebuild of the same version renders the same
/// images).
std::string renderKey(const Scene& scene, std::int32_t frame);

}  // namespace versor
