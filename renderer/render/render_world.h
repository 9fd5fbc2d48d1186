// Everything a sequence of frames shares, built once from a Scene: the Embree device, one
// prototype BVH per distinct mesh, one instance per object, the material of every instance's
// slots, and the environment map's sampling tables. Each frame only moves instances (top-level
// commit) and gathers that frame's lights.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "renderer/geometry/device.h"
#include "renderer/geometry/instanced_scene.h"
#include "renderer/integrator/surface_materials.h"
#include "renderer/lights/environment_map.h"
#include "renderer/lights/light_sampler.h"
#include "renderer/math/mat4.h"
#include "renderer/scene/scene.h"

namespace versor {

class RenderWorld {
public:
    /// Builds the geometry of `scene`, which must outlive the world. Objects are placed at their
    /// scene transforms. Throws versor::Error (e.g. EmbreeError) when geometry cannot be built.
    explicit RenderWorld(const Scene& scene);

    /// Moves every object: worldFromObject[i] is object i's matrix. Commits the top level only.
    void setObjectTransforms(std::span<const Mat4> worldFromObject);

    /// The lights of the current placement: emissive triangles in world space, point and
    /// directional lights, and the environment.
    LightSet gatherLights() const;

    const InstancedScene& geometry() const { return m_geometry; }
    const SurfaceMaterials& materials() const { return m_materials; }
    const Scene& scene() const { return m_scene; }
    const Device& device() const { return m_device; }

private:
    // The triangles of one object that are made of an emissive material.
    struct EmissiveObject {
        InstanceId instance;
        std::vector<std::uint32_t> triangles;
    };

    const Scene& m_scene;
    Device m_device;
    InstancedScene m_geometry;
    SurfaceMaterials m_materials;
    std::vector<EmissiveObject> m_emissiveObjects;
    std::shared_ptr<const EnvironmentMap> m_environmentMap;
};

}  // namespace versor
