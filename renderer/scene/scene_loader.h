// Reading a scene file (scenes/README.md documents the format) into a Scene. Everything the file
// names is loaded here, meshes and textures included, so a scene that loads renders; every
// problem is a SceneError naming the file, the line, the JSON path, what was expected and what
// was found.
#pragma once

#include <string>

#include "renderer/scene/gltf/gltf_scene.h"
#include "renderer/scene/scene.h"

namespace versor {

/// Loads the scene file at `path`. Relative paths inside it are resolved against its folder.
/// Throws SceneError (or IoError for an unreadable scene file); warns through the current
/// warning sink (core/warnings.h) for what it fixes itself, such as a quaternion that is not of
/// unit length. The scene file and every file it read (Scene::inputFiles) become inputs of the
/// run (core/run_inputs.h), which no output may replace.
/// A .gltf or .glb path is read as a glTF file (gltf/gltf_scene.h) with `gltf`'s choices, which
/// a JSON scene ignores.
Scene loadScene(const std::string& path, const GltfChoices& gltf = {});

/// Loads a scene from text, as if read from a file called `displayName` in folder `baseDir`.
/// The files it reads become inputs of the run; `displayName` does not (nothing was read there).
Scene loadSceneFromString(std::string text, const std::string& displayName, const std::string& baseDir);

}  // namespace versor
