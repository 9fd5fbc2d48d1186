// An MTL material as plain data, exactly as the file states it. Turning it into one of Versor's
// materials is the scene loader's business, not the geometry module's.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "renderer/math/rgb.h"

namespace versor {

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
    /// map_Kd: the diffuse texture, resolved against the MTL file's directory (Windows '\'
    /// separators turned into '/'); empty when there is none. Not checked for existence.
    std::filesystem::path diffuseMap;
    /// The MTL file, as reached from the OBJ's path, and the line of "newmtl", for messages.
    std::string file;
    int line = 0;
};

}  // namespace versor
