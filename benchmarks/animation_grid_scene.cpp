#include "benchmarks/animation_grid_scene.h"

#include <cassert>
#include <cmath>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "benchmarks/render_dense_mesh.h"
#include "renderer/animation/spin.h"
#include "renderer/core/error.h"
#include "renderer/scene/scene_loader.h"

namespace versor::bench {

namespace {

// Centre-to-centre distance of neighbouring instances: the knot fits in a unit sphere, so a
// turning knot never touches its neighbours.
constexpr double kSpacing = 2.4;
// The knots' centres are this high above the ground (radius 1): they never dip into it.
constexpr double kHeight = 1.05;

// Everything but the instances, through the scene loader like any scene file. `extent` is the
// grid's width; the camera stands back and up in proportion so that the whole grid is in view.
std::string baseSceneText(const GridSceneOptions& options, double extent) {
    return fmt::format(R"({{
  "animation": {{ "first_frame": 1, "last_frame": {frames} }},
  "camera": {{ "position": [0, {camY}, {camZ}], "look_at": [0, 0.6, 0], "fov": 45 }},
  "film": {{ "resolution": [{res}, {res}], "spp": {spp} }},
  "output": {{ "path": "frame.####.exr" }},
  "render": {{ "max_depth": 8, "seed": 1, "threads": {threads} }},
  "materials": {{
    "clay":   {{ "type": "diffuse", "albedo": [0.70, 0.66, 0.60] }},
    "ground": {{ "type": "diffuse", "albedo": [0.45, 0.45, 0.45] }}
  }},
  "objects": [
    {{ "name": "ground", "shape": "rectangle", "material": "ground", "scale": [{ground}, 1, {ground}] }}
  ],
  "lights": [ {{ "type": "directional", "direction": [-0.4, -1, -0.3], "irradiance": [2.5, 2.4, 2.2] }} ],
  "environment": {{ "color": [0.25, 0.30, 0.38] }}
}})",
                       fmt::arg("frames", options.frames), fmt::arg("camY", 0.6 * extent),
                       fmt::arg("camZ", 1.05 * extent), fmt::arg("res", options.resolution),
                       fmt::arg("spp", options.samplesPerPixel), fmt::arg("threads", options.threads),
                       fmt::arg("ground", 3.0 * extent));
}

// A rotation drawn uniformly from SO(3) (Shoemake's subgroup algorithm).
Quaternion randomRotation(std::mt19937_64& random) {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double u1 = unit(random), u2 = unit(random), u3 = unit(random);
    constexpr double kTwoPi = 2.0 * std::numbers::pi;
    const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
    return normalize(Quaternion{a * std::sin(kTwoPi * u2), a * std::cos(kTwoPi * u2), b * std::sin(kTwoPi * u3),
                                b * std::cos(kTwoPi * u3)});
}

// One turn (either way round) about an axis tilted off +y, after a random base rotation.
RotationTrack spinningRotation(std::mt19937_64& random, int index, int frames) {
    std::uniform_real_distribution<double> tilt(-0.4, 0.4);
    Spin spin;
    spin.axis = normalize(Vec3{tilt(random), 1.0, tilt(random)});
    spin.degrees = index % 4 == 0 ? 360.0 : -360.0;
    spin.startFrame = 1;
    spin.endFrame = frames;
    spin.loop = true;
    return RotationTrack(spinKeys(spin, randomRotation(random)), RotationInterpolation::Slerp);
}

// Slerp through 4 random rotations, keyed at the first and last frames and evenly between.
RotationTrack keyedRotation(std::mt19937_64& random, int frames) {
    constexpr int kKeys = 4;
    std::vector<RotationKey> keys;
    for (int k = 0; k < kKeys; ++k) {
        RotationKey key;
        key.frame = 1.0 + (frames - 1) * double(k) / (kKeys - 1);
        key.rotation = randomRotation(random);
        keys.push_back(key);
    }
    return RotationTrack(std::move(keys), RotationInterpolation::Slerp);
}

std::size_t materialIndex(const Scene& scene, const std::string& name) {
    for (std::size_t i = 0; i < scene.materials.size(); ++i)
        if (scene.materials[i].name == name) return i;
    throw Error(fmt::format("{}: no material named \"{}\"", scene.sourcePath, name));
}

}  // namespace

Scene makeInstanceGridScene(const GridSceneOptions& options) {
    assert(options.instances >= 1 && options.frames >= 2);
    const int side = static_cast<int>(std::ceil(std::sqrt(double(options.instances))));
    const double extent = side * kSpacing + 1.0;
    Scene scene =
        loadSceneFromString(baseSceneText(options, extent), "animation_benchmark grid scene", options.outputFolder);

    MeshAsset asset;
    asset.source = "generated torus knot";
    asset.mesh = makeTorusKnotMesh(options.knotSegments, options.knotSides);
    asset.slotMaterials = {std::nullopt};
    scene.meshes.push_back(std::move(asset));
    const std::size_t mesh = scene.meshes.size() - 1;
    const std::size_t clay = materialIndex(scene, "clay");

    std::mt19937_64 random(20240611);
    for (int i = 0; i < options.instances; ++i) {
        const int row = i / side, column = i % side;
        const double half = 0.5 * (side - 1);
        SceneObject object;
        object.name = fmt::format("knot {}", i);
        object.mesh = mesh;
        object.slotMaterials = {clay};
        object.worldFromObject.translation =
            VectorTrack(Vec3{(column - half) * kSpacing, kHeight, (row - half) * kSpacing});
        object.worldFromObject.rotation =
            i % 2 == 0 ? spinningRotation(random, i, options.frames) : keyedRotation(random, options.frames);
        scene.objects.push_back(std::move(object));
    }
    return scene;
}

std::size_t instancedTriangleCount(const Scene& scene) {
    std::size_t count = 0;
    for (const SceneObject& object : scene.objects) count += scene.meshes[object.mesh].mesh.triangles.size();
    return count;
}

}  // namespace versor::bench
