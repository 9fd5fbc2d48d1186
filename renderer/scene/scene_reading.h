// The parts of the scene loader, each reading one section of the file into the Scene being
// built. Internal to the loader (scene_loader.cpp calls them in order).
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "renderer/animation/animated_transform.h"
#include "renderer/image/image_reader.h"
#include "renderer/image/texture_map.h"
#include "renderer/math/euler_angles.h"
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
    /// Textures by resolved path and colour encoding, so materials naming one file for the same
    /// use (colour or data) share it.
    std::map<std::pair<std::string, ColorEncoding>, std::shared_ptr<const Texture>> texturesByPath;
    /// Meshes by resolved path or shape name, so objects naming one source share its BVH.
    std::map<std::string, std::size_t> meshesBySource;
    /// The emissive materials given a "power" (watts per channel), by index into
    /// scene.materials: resolveEmitterPower turns each into a radiance per object.
    std::map<std::size_t, Vec3> emitterWatts;

    /// `relative` resolved against the scene's folder (absolute paths stay as they are).
    std::filesystem::path resolve(const std::string& relative) const;
};

/// A rotation in any of its forms (see scenes/README.md, "Rotations").
Quaternion readRotation(const JsonNode& node);

/// A rotation as the file wrote it: with its Euler angles (radians) and sequence when written
/// as Euler angles, which an Euler-interpolated track blends as written.
struct WrittenRotation {
    Quaternion rotation;
    std::optional<EulerAngles> eulerRadians;
    EulerSequence eulerSequence;
};

/// As readRotation, keeping the written form.
WrittenRotation readWrittenRotation(const JsonNode& node);

/// "XYZ" ... "ZYX".
EulerOrder readEulerOrder(const JsonNode& node);
/// "extrinsic" or "intrinsic".
EulerConvention readEulerConvention(const JsonNode& node);

/// A scale: one number or [x, y, z]. 0 on an axis is an error unless `allowZero` (an animated
/// key, where the object is hidden for that instant).
Vec3 readScale(const JsonNode& node, bool allowZero);

/// A colour: 3 finite numbers, each >= 0 (and <= 1 when `reflectance`).
Rgb readColor(const JsonNode& node, bool reflectance);

/// The "animation" section.
AnimationSettings readAnimation(const JsonNode& node);

/// The "lights" array.
void readLights(Scene& scene, const JsonNode& lights);

/// Gives every object that uses an emissive material with a "power" its own copy of that
/// material, of radiance P / (pi A sides), A the world-space area of the object's triangles
/// made of it at the first frame (scenes/README.md, "Emitters in watts"). After readObjects.
void resolveEmitterPower(SceneReading& reading);

/// An object's placement over the frames: static "translation"/"rotation"/"scale", their
/// start/end forms ("orientation" for the rotation), "keyframes", or a "spin" (scenes/README.md,
/// "Animation"). Needs scene.animation read first.
AnimatedTransform readObjectTransform(const SceneReading& reading, const JsonNode& object);

/// The camera's pose over the frames, from the camera section: "position" with "look_at"/"up"
/// or "rotation", their start/end forms, or "keyframes". Sets `lookDistance` to the distance to
/// the look-at point at the first frame when there is one (the default focus distance).
AnimatedTransform readCameraTransform(const SceneReading& reading, const JsonNode& camera,
                                      std::optional<double>& lookDistance);

/// The "materials" object.
void readMaterials(SceneReading& reading, const JsonNode& materials);

/// The texture at resolved `path` read with `encoding` (ColorEncoding::Srgb for a colour map,
/// Linear for a data map), loaded once per path and encoding. Throws versor::Error (IoError).
std::shared_ptr<const Texture> loadTexture(SceneReading& reading, const std::string& path, ColorEncoding encoding);

/// The texture map `node` gives: a file name, or an object with "file" and optional "wrap",
/// "filter", "offset", "rotation", "scale" (scenes/README.md, "Textures"); the file is read with
/// `encoding` (see loadTexture). Errors point at the offending value.
TextureMap readTextureMap(SceneReading& reading, const JsonNode& node, ColorEncoding encoding);

/// The material a scene file's name at `node` means; an error with the nearest name otherwise.
std::size_t findMaterial(const SceneReading& reading, const JsonNode& node);

/// An object that places a glTF file ({"gltf": ...}; scenes/README.md, "glTF files"): the file's
/// meshes and materials, its nodes below the object's transform, named "<name>/<node>"; an
/// unnamed object is "objects/<index>".
void readGltfObject(SceneReading& reading, const JsonNode& object, std::size_t index);

/// The "objects" array (meshes are loaded here, once per file or shape).
void readObjects(SceneReading& reading, const JsonNode& objects);

}  // namespace versor
