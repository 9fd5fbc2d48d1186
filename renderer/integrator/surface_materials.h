// Which material each triangle of each instance is made of: for every instance, one material per
// material slot of its prototype mesh, with the shading facts the path tracer needs at every hit
// (SurfaceShading) worked out once. Built once per sequence.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "renderer/geometry/hit.h"
#include "renderer/integrator/bsdf.h"
#include "renderer/integrator/material.h"
#include "renderer/math/vec2.h"

namespace versor {

/// What the path tracer needs of a material at a hit, worked out once per slot: the material,
/// its emitter part, whether it is glass, and its BSDF when that does not vary over the surface.
struct SurfaceShading {
    const Material* material = nullptr;
    /// What the surface emits, or nullptr.
    const EmissiveMaterial* emitter = nullptr;
    /// The texture the emitter's radiance is multiplied by, or nullptr (Material::emissionTexture).
    const TextureMap* emissionTexture = nullptr;
    /// False for a surface that only emits; a principled material may emit and reflect.
    bool reflects = true;
    /// Glass keeps its normals where opaque surfaces are shaded two-sided.
    bool dielectric = false;
    /// The BSDF is a DiffuseBsdf wherever it is evaluated (a diffuse material, textured or not).
    bool diffuse = false;
    /// The material when it is a principled one whose surface rays may pass through (its
    /// coverage's letsRaysThrough(): MaterialHitFilter reads it), else nullptr.
    const PrincipledMaterial* passable = nullptr;
    /// makeBsdf(*material, any point) for a material that reads no texture where it is shaded
    /// (hasUniformBsdf) on a mesh without vertex colours; nullopt for a textured material or a
    /// mesh with colours (makeBsdf at the hit's TexturePoint and colour, which only then are
    /// worked out: most surfaces need neither, and a hit does not carry them) and for a surface
    /// that only emits.
    std::optional<Bsdf> uniformBsdf;
    /// The mesh has vertex colours (TriangleMesh::colors), which multiply the material's base
    /// colour or albedo at each hit.
    bool vertexColors = false;
    /// The normal map, or nullptr (Material::normalMap); only a textured material has one.
    const NormalMap* normalMap = nullptr;
    /// The surface is a shadow catcher's (SceneObject::shadowCatcher): camera rays that hit it
    /// see the background and record its shadow; other rays see its material.
    bool shadowCatcher = false;
};

class SurfaceMaterials {
public:
    /// Appends the slots of the next instance (instances are added in InstanceId order), whose
    /// mesh has vertex colours when `vertexColors`. The materials must outlive this table and not
    /// change while it is used.
    void addInstance(std::span<const Material* const> slotMaterials, bool shadowCatcher = false,
                     bool vertexColors = false) {
        m_firstSlot.push_back(static_cast<std::uint32_t>(m_slots.size()));
        for (const Material* material : slotMaterials) {
            m_slots.push_back(shadingOf(*material, vertexColors));
            m_slots.back().shadowCatcher = shadowCatcher;
        }
        m_hasShadowCatcher = m_hasShadowCatcher || shadowCatcher;
    }

    /// Whether some instance is a shadow catcher (the film then keeps what they catch).
    bool hasShadowCatcher() const { return m_hasShadowCatcher; }

    /// The material of slot `slot` of `instance`; both in range.
    const Material& at(InstanceId instance, std::uint32_t slot) const { return *shading(instance, slot).material; }

    /// The shading of slot `slot` of `instance`; both in range.
    const SurfaceShading& shading(InstanceId instance, std::uint32_t slot) const {
        return m_slots[m_firstSlot[static_cast<std::size_t>(instance)] + slot];
    }

    std::size_t instanceCount() const { return m_firstSlot.size(); }

private:
    static SurfaceShading shadingOf(const Material& material, bool vertexColors) {
        SurfaceShading s;
        s.vertexColors = vertexColors;
        s.material = &material;
        s.emitter = material.emissive();
        s.emissionTexture = material.emissionTexture();
        s.normalMap = material.normalMap();
        s.dielectric = material.isDielectric();
        s.diffuse = std::holds_alternative<DiffuseMaterial>(material.model);
        s.reflects = material.reflects();
        if (const auto* principled = std::get_if<PrincipledMaterial>(&material.model))
            if (principled->coverage.letsRaysThrough()) s.passable = principled;
        if (s.reflects && !vertexColors && hasUniformBsdf(material)) s.uniformBsdf = makeBsdf(material, TexturePoint{});
        return s;
    }

    std::vector<std::uint32_t> m_firstSlot;
    std::vector<SurfaceShading> m_slots;
    bool m_hasShadowCatcher = false;
};

}  // namespace versor
