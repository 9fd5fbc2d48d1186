// Emissive materials given in watts: each object using one gets its own copy of the material,
// whose radiance makes that object emit the power (scenes/README.md, "Emitters in watts").
// Per object, as a lamp's wattage is: two bulbs of one material each emit P. The area is the
// object's world-space area at the scene's first frame; an animated scale changes the area
// later frames emit from, but not their radiance.
#include <cmath>
#include <map>
#include <numbers>

#include "renderer/math/mat4.h"
#include "renderer/math/trs_transform.h"
#include "renderer/scene/scene_reading.h"

namespace versor {
namespace {

// World-space area (m^2) of the triangles of `mesh` whose slot is made of `material` in
// `object`, placed by `worldFromObject`; in double, as the renderer transforms emitters.
double emittingArea(const SceneObject& object, const TriangleMesh& mesh, std::size_t material,
                    const Mat4& worldFromObject) {
    double area = 0.0;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        if (object.slotMaterials[mesh.materialSlot(t)] != material) continue;
        const Triangle& tri = mesh.triangles[t];
        const Vec3 p0 = transformPoint(worldFromObject, Vec3(mesh.positions[tri[0]]));
        const Vec3 p1 = transformPoint(worldFromObject, Vec3(mesh.positions[tri[1]]));
        const Vec3 p2 = transformPoint(worldFromObject, Vec3(mesh.positions[tri[2]]));
        area += 0.5 * length(cross(p1 - p0, p2 - p0));
    }
    return area;
}

}  // namespace

void resolveEmitterPower(SceneReading& reading) {
    if (reading.emitterWatts.empty()) return;
    Scene& scene = reading.scene;
    for (SceneObject& object : scene.objects) {
        const Mat4 worldFromObject = toMatrix(object.worldFromObject.at(scene.animation.firstFrame));
        const TriangleMesh& mesh = scene.meshes[object.mesh].mesh;
        // One copy per material of this object, shared by its slots of that material: the
        // power is the object's, over all of them.
        std::map<std::size_t, std::size_t> copyOf;
        for (std::size_t& slotMaterial : object.slotMaterials) {
            const auto watts = reading.emitterWatts.find(slotMaterial);
            if (watts == reading.emitterWatts.end()) continue;
            auto [copy, isNew] = copyOf.try_emplace(slotMaterial, scene.materials.size());
            if (isNew) {
                Material material = scene.materials[slotMaterial];
                EmissiveMaterial& emissive = std::get<EmissiveMaterial>(material.model);
                const double area = emittingArea(object, mesh, slotMaterial, worldFromObject);
                const double sides = emissive.twoSided ? 2.0 : 1.0;
                // An object of zero area (all of it scaled flat) has no surface to emit from.
                emissive.radiance =
                    area > 0.0 ? Rgb(watts->second / (std::numbers::pi * area * sides)) : Rgb{0.0f, 0.0f, 0.0f};
                scene.materials.push_back(std::move(material));
            }
            slotMaterial = copy->second;
        }
    }
}

}  // namespace versor
