// Everything a sequence of frames shares, built once from a Scene: the Embree device, one
// prototype BVH per distinct mesh, one instance per object, the material of every instance's
// slots, and the environment map's sampling tables. Each frame only places instances (sharp, or
// moving over the shutter for motion blur; a top-level commit) and gathers that frame's lights.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "renderer/geometry/device.h"
#include "renderer/geometry/instanced_scene.h"
#include "renderer/integrator/material_hit_filter.h"
#include "renderer/integrator/surface_materials.h"
#include "renderer/lights/environment_map.h"
#include "renderer/lights/light_sampler.h"
#include "renderer/math/mat4.h"
#include "renderer/math/trs_transform.h"
#include "renderer/scene/scene.h"

namespace versor {

class RenderWorld {
public:
    /// Builds the geometry of `scene`, which must outlive the world. Objects are placed at their
    /// scene transforms. Throws versor::Error (e.g. EmbreeError) when geometry cannot be built.
    explicit RenderWorld(const Scene& scene);

    /// Moves every object: worldFromObject[i] is object i's matrix (visible, not moving).
    /// Commits the top level only. Throws versor::Error naming the object for a singular matrix.
    void setObjectTransforms(std::span<const Mat4> worldFromObject);

    /// Places every object sharp for a frame: transforms[i] is object i's (one per scene object,
    /// rotations unit). An object with a zero scale component is hidden for the frame instead
    /// (there is nothing to trace), and shown again by a later placement. A mirroring scale
    /// (negative determinant) is fine: normals stay on the outside and one-sided emitters keep
    /// emitting from their front. Motion from setObjectMotion is dropped. Commits. Throws
    /// versor::Error for a count that is not the number of objects, or naming the object for a
    /// transform Embree cannot trace (not finite, beyond float range).
    void setObjectTransforms(std::span<const TrsTransform> transforms);

    /// Makes object `object` move over the frame's shutter: `steps` are its transforms at
    /// uniform times from shutter open to close (2 to 129, as motionSteps gives them; rays of
    /// time t in [0, 1] see it interpolated as InstancedScene::setInstanceMotion says). Equal
    /// steps place it sharp (no motion cost). A scale component that is zero in every step
    /// hides the object; zero at some steps only, it stands in as 1e-6 of that component's
    /// largest magnitude over the steps (the object shrinks to a millionth instead of nothing,
    /// which Embree can interpolate). Does NOT commit: call commit() after the frame's last
    /// placement. Throws versor::Error for an object index out of range, or naming the object
    /// for steps InstancedScene::setInstanceMotion refuses (e.g. a scale changing sign).
    void setObjectMotion(std::size_t object, std::span<const TrsTransform> steps);

    /// Commits the placements made since the last commit (the top level only).
    void commit();

    /// True if some object moves over the shutter (then render with motion blur on).
    bool hasMotion() const;

    /// The lights of the current placement: emissive triangles of the visible objects that do
    /// not move during the shutter, in world space, point and directional lights, and the
    /// environment. Moving emitters are left out of next-event estimation: the light sampler
    /// needs fixed world triangles, and a moving emitter's triangles are somewhere else at
    /// every ray time. BSDF-sampled rays still find them, with MIS weight 1 (no competing
    /// strategy), which keeps the estimate unbiased at the cost of more noise near them. So are
    /// emitters whose emission a texture modulates (Material::emissionTexture): an area light
    /// emits one radiance over its triangle, and a texture's would not match it.
    LightSet gatherLights() const;

    const InstancedScene& geometry() const { return m_geometry; }
    const SurfaceMaterials& materials() const { return m_materials; }
    const Scene& scene() const { return m_scene; }
    const Device& device() const { return m_device; }

private:
    // The triangles of one object that are made of an emissive material without an emission
    // texture: the ones next-event estimation samples.
    struct EmissiveObject {
        InstanceId instance;
        std::vector<std::uint32_t> triangles;
    };

    InstanceId instanceOf(std::size_t object) const;

    const Scene& m_scene;
    Device m_device;
    InstancedScene m_geometry;
    SurfaceMaterials m_materials;
    // Given to the prototypes of the meshes that some object covers with a material rays may
    // pass through (alpha, single-sided), and to no other.
    MaterialHitFilter m_hitFilter{m_geometry, m_materials};
    std::vector<EmissiveObject> m_emissiveObjects;
    std::shared_ptr<const EnvironmentMap> m_environmentMap;
    // Scratch for setObjectMotion, kept to reuse its capacity from frame to frame.
    std::vector<TrsTransform> m_steps;
};

}  // namespace versor
