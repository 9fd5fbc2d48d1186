// The parts of the scene loader, each reading one section of the file into the Scene being
// built. Internal to the loader (scene_loader.cpp calls them in order).
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "renderer/scene/json_node.h"
#include "renderer/scene/scene.h"

namespace versor {

/// What the readers share while one scene loads.
struct SceneReading {
    Scene& scene;
    /// The scene file's folder, against which its relative paths resolve.
    std::filesystem::path baseDir;
    /// Material names to indices into scene.materials.
    std::map<std::string, std::size_t, std::less<>> materialsByName;
    /// Textures by resolved path, so materials naming one file share it.
    std::map<std::string, std::shared_ptr<const Texture>> texturesByPath;
    /// Meshes by resolved path or shape name, so objects naming one source share its BVH.
    std::map<std::string, std::size_t> meshesBySource;

    /// `relative` resolved against the scene's folder (absolute paths stay as they are).
    std::filesystem::path resolve(const std::string& relative) const;
};

/// A rotation in any of its forms (see scenes/README.md, "Rotations").
Quaternion readRotation(const JsonNode& node);

/// A colour: 3 finite numbers, each >= 0 (and <= 1 when `reflectance`).
Rgb readColor(const JsonNode& node, bool reflectance);

/// The translation, rotation and scale keys of `node` (each optional) as a transform.
TrsTransform readTransformKeys(const JsonNode& node);

/// The "materials" object.
void readMaterials(SceneReading& reading, const JsonNode& materials);

/// The texture at resolved `path`, loaded once per path. Throws versor::Error (IoError).
std::shared_ptr<const Texture> loadTexture(SceneReading& reading, const std::string& path);

/// The texture file `node` names, loaded once per path; errors point at `node`.
std::shared_ptr<const Texture> readTexture(SceneReading& reading, const JsonNode& node);

/// The "objects" array (meshes are loaded here, once per file or shape).
void readObjects(SceneReading& reading, const JsonNode& objects);

}  // namespace versor
