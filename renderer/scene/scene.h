// The scene as plain data: what the loader produces from a scene file and what the renderer
// turns into Embree geometry, lights and a camera for each frame. Nothing here refers to JSON or
// to Embree.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "renderer/film/film.h"
#include "renderer/geometry/triangle_mesh.h"
#include "renderer/image/exr_writer.h"
#include "renderer/image/image.h"
#include "renderer/integrator/camera.h"
#include "renderer/integrator/material.h"
#include "renderer/math/quaternion.h"
#include "renderer/math/rgb.h"
#include "renderer/math/trs_transform.h"
#include "renderer/math/vec3.h"

namespace versor {

/// A mesh loaded once and shared by every object that names the same file or shape.
struct MeshAsset {
    /// The file path or the built-in shape name it was made from (the sharing key).
    std::string source;
    TriangleMesh mesh;
    /// For each material slot of the mesh, the material an OBJ's MTL defines for it, if any
    /// (an index into Scene::materials).
    std::vector<std::optional<std::size_t>> slotMaterials;
};

/// One placed copy of a mesh.
struct SceneObject {
    std::string name;
    /// Index into Scene::meshes.
    std::size_t mesh = 0;
    /// The material of each of the mesh's slots (indices into Scene::materials).
    std::vector<std::size_t> slotMaterials;
    TrsTransform worldFromObject;
};

struct CameraSettings {
    /// Position and rotation; the scale is always 1. The camera looks down its local -z.
    TrsTransform worldFromCamera;
    double verticalFovDegrees = 40.0;
    ThinLens lens;
};

/// The largest image side a scene or the command line may ask for.
inline constexpr int kMaxImageSide = 65536;

struct OutputSettings {
    int width = 640;
    int height = 480;
    int samplesPerPixel = 64;
    /// The EXR path, resolved against the scene file's folder.
    std::string path;
    ExrPixelType pixelType = ExrPixelType::Half;
    ExrCompression compression = ExrCompression::Zip;
    /// The AOVs written beside R, G, B, A.
    FilmOptions aovs;
    /// Also write a tone-mapped PNG beside the EXR.
    bool preview = false;
};

struct RenderSettings {
    int maxDepth = 8;
    std::uint64_t seed = 0;
    /// Russian roulette may end paths from this many bounces on.
    int russianRouletteStartDepth = 3;
    /// Worker threads; 0 means all.
    int threads = 0;
};

/// A point light radiating `intensity` (W/sr) equally in every direction.
struct PointLightSettings {
    Vec3 position;
    Rgb intensity;
};

/// A light from infinitely far away travelling along `direction`, giving `irradiance` (W/m^2)
/// on a surface facing it.
struct DirectionalLightSettings {
    Vec3 direction;
    Rgb irradiance;
};

/// Radiance arriving from infinitely far away: a constant colour, or an equirectangular image
/// scaled by `intensity` and turned by `rotation`.
struct EnvironmentSettings {
    Rgb color{0, 0, 0};
    std::optional<Image> image;
    std::string imagePath;
    float intensity = 1.0f;
    Quaternion rotation = Quaternion::identity();
};

struct Scene {
    /// The scene file, as the user named it (for messages and metadata).
    std::string sourcePath;
    /// A hash of the scene file's bytes (hex), recorded in every frame it renders.
    std::string sourceHash;
    CameraSettings camera;
    OutputSettings output;
    RenderSettings render;
    std::vector<Material> materials;
    std::vector<MeshAsset> meshes;
    std::vector<SceneObject> objects;
    std::vector<PointLightSettings> pointLights;
    std::vector<DirectionalLightSettings> directionalLights;
    EnvironmentSettings environment;
};

}  // namespace versor
