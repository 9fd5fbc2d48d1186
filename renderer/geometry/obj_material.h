// An MTL material as plain data, exactly as the file states it. Turning it into one of Versor's
// materials is the scene loader's business, not the geometry module's.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "renderer/math/rgb.h"
#include "renderer/math/vec2.h"

namespace versor {

/// A texture an MTL statement names, with the options Versor applies; the others (-mm, -t,
/// -texres, -imfchan, -blendu/v, -boost, -cc) are ignored.
struct ObjTexture {
    /// Resolved against the MTL file's directory (Windows '\' separators turned into '/'); not
    /// checked for existence.
    std::filesystem::path file;
    /// -s u v and -o u v: the texture coordinates are scaled, then offset (OBJ's texture space,
    /// v up). A third (w) component is ignored.
    Vec2f scale{1, 1}, offset{0, 0};
    /// -clamp on: clamp instead of repeat.
    bool clamp = false;
    /// -bm: the strength of a bump or normal map.
    float bumpMultiplier = 1;

    bool operator==(const ObjTexture&) const = default;
};

/// One "newmtl" block of an MTL file. Values the file leaves out keep tinyobjloader's defaults
/// (colours 0, Ns 1, Ni 1, d 1, illum 0); a colour given as one number is grey (r = g = b).
struct ObjMaterial {
    /// The name after "newmtl", which usemtl lines (and so TriangleMesh::materialSlotNames) use.
    std::string name;
    /// Kd: diffuse reflectance.
    Rgb diffuse;
    /// Ks: specular reflectance.
    Rgb specular;
    /// Ke: emitted radiance.
    Rgb emission;
    /// Ns: Phong specular exponent.
    float shininess = 1;
    /// Ni: index of refraction.
    float ior = 1;
    /// d: dissolve, 1 opaque ... 0 transparent (from "Tr" as 1 - Tr when there is no "d").
    float dissolve = 1;
    /// illum: the illumination model number.
    int illum = 0;
    /// Pr and Pm, the PBR extension's roughness and metallic, where the file gives them.
    std::optional<float> roughness, metallic;
    /// Pc and Pcr: the PBR extension's clearcoat and its roughness, where the file gives them.
    std::optional<float> clearcoat, clearcoatRoughness;
    /// Ps (sheen) and aniso: PBR extension keys Versor has no model for, where given.
    std::optional<float> sheen, anisotropy;
    /// map_Kd (diffuse), map_Pr (roughness), map_Pm (metallic), map_Ke (emission), norm (a
    /// tangent-space normal map), map_Bump or bump (a bump map: Blender writes its normal maps
    /// there), map_d (alpha).
    std::optional<ObjTexture> diffuseMap, roughnessMap, metallicMap, emissionMap, normalMap, bumpMap, alphaMap;
    /// The MTL file, as reached from the OBJ's path, and the line of "newmtl", for messages.
    std::string file;
    int line = 0;
};

}  // namespace versor
