// The HitFilter (renderer/geometry/hit_filter.h) of the materials whose surfaces rays may pass
// through (SurfaceCoverage::letsRaysThrough): a principled material's alpha mask, its
// stochastic transparency and its single-sided back face.
#pragma once

#include "renderer/geometry/hit_filter.h"
#include "renderer/geometry/instanced_scene.h"
#include "renderer/integrator/material.h"
#include "renderer/integrator/surface_materials.h"

namespace versor {

class MaterialHitFilter final : public HitFilter {
public:
    /// Both must outlive the filter; `materials` must hold every instance of `scene` by the time
    /// it is first traced.
    MaterialHitFilter(const InstancedScene& scene, const SurfaceMaterials& materials)
        : m_scene(scene), m_materials(materials) {}

    /// True if a surface of `material` may let rays through, so that the prototypes it covers
    /// need this filter.
    static bool isNeededBy(const Material& material);

    /// A back face of a single-sided material is refused; then by alpha mode: Opaque keeps the
    /// hit, Mask keeps it where alpha >= alpha_cutoff, Blend keeps it when a number in [0, 1)
    /// hashed from the ray's key and kind, the instance and the triangle (blendDraw) is below alpha.
    /// Alpha is the material's times its base colour texture's alpha read at the candidate's uv
    /// at full resolution (the filter knows no ray cone to pick a mip level by).
    bool keeps(const CandidateHit& candidate) const noexcept override;

    /// The blend decision's number: uniform in [0, 1) over keys, independent between rays
    /// whose keys or kinds differ and between triangles, the same for the same ray and triangle.
    static float blendDraw(const CandidateHit& candidate);

private:
    const InstancedScene& m_scene;
    const SurfaceMaterials& m_materials;
};

}  // namespace versor
