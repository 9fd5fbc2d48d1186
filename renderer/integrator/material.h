// What a surface does with light: the five material models a scene can give an object, and the
// BSDF each one becomes at a shading point.
#pragma once

#include <optional>
#include <string>
#include <variant>

#include "renderer/image/texture_map.h"
#include "renderer/integrator/bsdf.h"
#include "renderer/integrator/normal_mapping.h"
#include "renderer/integrator/surface_coverage.h"
#include "renderer/math/rgb.h"

namespace versor {

/// Lambertian reflection; the albedo comes from a texture when one is given.
struct DiffuseMaterial {
    Rgb albedo{0.8f, 0.8f, 0.8f};
    /// Its texture (sRGB-decoded colour) is shared by every material that names the same file.
    std::optional<TextureMap> albedoTexture;
};

/// A rough metal: GGX microfacets, `color` the reflectance at normal incidence (Schlick).
struct ConductorMaterial {
    Rgb color{0.9f, 0.9f, 0.9f};
    /// Perceptual roughness in [0, 1]; 0 is a perfect mirror.
    float roughness = 0.2f;
};

/// Smooth glass: reflection and refraction by Fresnel.
struct DielectricMaterial {
    /// Index of refraction relative to the outside (the side the geometric normal points to).
    float ior = 1.5f;
};

/// A light-emitting surface that reflects nothing: every object made of it is an area light.
struct EmissiveMaterial {
    /// Emitted radiance, W / (m^2 sr) per channel.
    Rgb radiance{1, 1, 1};
    /// One-sided lights emit from the front face only (the side of the geometric normal).
    bool twoSided = false;
};

/// glTF's metallic-roughness material (PrincipledBsdf); the base colour comes from a texture
/// when one is given. With `emission` (glTF's emissive factor times KHR_materials_
/// emissive_strength) it is also an area light, from its front face, that reflects as well.
struct PrincipledMaterial {
    PrincipledParameters parameters;
    /// Its texture (sRGB-decoded colour) is shared by every material that names the same file.
    std::optional<TextureMap> baseColorTexture;
    /// Multiplies the base colour texture's colour: glTF's baseColorFactor beside a texture (the
    /// scene format gives one or the other, and leaves it white).
    Rgb baseColorTextureFactor{1.0f, 1.0f, 1.0f};
    /// glTF's metallicRoughnessTexture (linear data): its G channel multiplies
    /// parameters.roughness and its B channel parameters.metallic.
    std::optional<TextureMap> metallicRoughnessTexture;
    /// Separate roughness and metallic maps (linear data, their first channel multiplying the
    /// factor), as Substance exports and MTL's map_Pr and map_Pm give them.
    std::optional<TextureMap> roughnessTexture, metallicTexture;
    std::optional<EmissiveMaterial> emission;
    /// glTF's emissiveTexture (sRGB-decoded colour), multiplying emission->radiance where a
    /// path finds the surface (present only with `emission`).
    std::optional<TextureMap> emissionTexture;
    /// glTF's normalTexture (linear data, normal_mapping.h); the meshes it is read on have
    /// tangents.
    std::optional<NormalMap> normalMap;
    /// glTF's alpha and doubleSided (MaterialHitFilter applies them).
    SurfaceCoverage coverage;
};

struct Material {
    std::string name;
    std::variant<DiffuseMaterial, ConductorMaterial, DielectricMaterial, PrincipledMaterial, EmissiveMaterial> model;

    /// What the surface emits, or nullptr: an emissive material's whole model, or a principled
    /// material's emission.
    const EmissiveMaterial* emissive() const {
        if (const auto* principled = std::get_if<PrincipledMaterial>(&model))
            return principled->emission ? &*principled->emission : nullptr;
        return std::get_if<EmissiveMaterial>(&model);
    }
    /// The texture a principled material's emission is multiplied by, or nullptr.
    const TextureMap* emissionTexture() const {
        const auto* principled = std::get_if<PrincipledMaterial>(&model);
        return principled && principled->emissionTexture ? &*principled->emissionTexture : nullptr;
    }
    /// The normal map of a principled material, or nullptr.
    const NormalMap* normalMap() const {
        const auto* principled = std::get_if<PrincipledMaterial>(&model);
        return principled && principled->normalMap ? &*principled->normalMap : nullptr;
    }
    /// False for an emissive material, which reflects nothing.
    bool reflects() const { return !std::holds_alternative<EmissiveMaterial>(model); }
    /// Glass, or a principled material that transmits: either refracts, so which side is inside
    /// matters (SurfaceShading::dielectric).
    bool isDielectric() const {
        if (const auto* principled = std::get_if<PrincipledMaterial>(&model))
            return principled->parameters.transmission > 0.0f;
        return std::holds_alternative<DielectricMaterial>(model);
    }
};

/// The BSDF of a non-emissive material where its textures are read at `point`, its albedo or
/// base colour multiplied by the surface's `vertexColor` (white: a mesh without colours, which
/// multiplies nothing to the bit); nothing for an emitter.
inline std::optional<Bsdf> makeBsdf(const Material& material, const TexturePoint& point,
                                    const Rgb& vertexColor = Rgb{1.0f, 1.0f, 1.0f}) {
    struct Visitor {
        const TexturePoint& point;
        const Rgb& vertexColor;
        std::optional<Bsdf> operator()(const DiffuseMaterial& m) const {
            return DiffuseBsdf(
                hadamard(m.albedoTexture ? m.albedoTexture->lookup(point).rgb() : m.albedo, vertexColor));
        }
        std::optional<Bsdf> operator()(const ConductorMaterial& m) const {
            return RoughConductorBsdf(m.color, m.roughness);
        }
        std::optional<Bsdf> operator()(const DielectricMaterial& m) const { return SmoothDielectricBsdf(m.ior); }
        std::optional<Bsdf> operator()(const PrincipledMaterial& m) const {
            PrincipledParameters p = m.parameters;
            if (m.baseColorTexture)
                p.baseColor = hadamard(m.baseColorTexture->lookup(point).rgb(), m.baseColorTextureFactor);
            p.baseColor = hadamard(p.baseColor, vertexColor);
            if (m.metallicRoughnessTexture) {
                // glTF's packing: roughness in G, metallic in B (R is free, e.g. for occlusion).
                const Rgba texel = m.metallicRoughnessTexture->lookup(point);
                p.roughness *= texel.g;
                p.metallic *= texel.b;
            }
            if (m.roughnessTexture) p.roughness *= m.roughnessTexture->lookup(point).r;
            if (m.metallicTexture) p.metallic *= m.metallicTexture->lookup(point).r;
            return PrincipledBsdf(p);
        }
        std::optional<Bsdf> operator()(const EmissiveMaterial&) const { return std::nullopt; }
    };
    return std::visit(Visitor{point, vertexColor}, material.model);
}

/// True when no texture is read where the material is shaded: makeBsdf(material, point) is the
/// same for every point (no texture feeds it), so it can be made once, and no normal map turns
/// the shading normal. Keep it beside makeBsdf: a model that gains a texture must answer false
/// here.
inline bool hasUniformBsdf(const Material& material) {
    // One overload per model, like makeBsdf's visitor, so a new model must decide here too.
    struct Visitor {
        bool operator()(const DiffuseMaterial& m) const { return !m.albedoTexture; }
        bool operator()(const ConductorMaterial&) const { return true; }
        bool operator()(const DielectricMaterial&) const { return true; }
        bool operator()(const PrincipledMaterial& m) const {
            return !m.baseColorTexture && !m.metallicRoughnessTexture && !m.roughnessTexture && !m.metallicTexture &&
                   !m.normalMap;
        }
        bool operator()(const EmissiveMaterial&) const { return true; }
    };
    return std::visit(Visitor{}, material.model);
}

}  // namespace versor
