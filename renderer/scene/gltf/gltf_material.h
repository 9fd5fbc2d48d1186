// glTF materials as Versor's: the metallic-roughness model and the extensions
// KHR_materials_emissive_strength, _ior, _specular, _transmission, _clearcoat and _unlit and
// KHR_texture_transform map one to one onto the principled material (scenes/README.md, "glTF
// files", has the table); what has no counterpart is named in a warning.
#pragma once

#include <map>
#include <memory>
#include <utility>

#include "renderer/image/image_reader.h"
#include "renderer/image/texture.h"
#include "renderer/integrator/material.h"
#include "renderer/scene/gltf/gltf_file.h"

namespace versor {

/// The textures made of a file's images, each image decoded once per colour encoding.
using GltfTextureCache = std::map<std::pair<int, ColorEncoding>, std::shared_ptr<const Texture>>;

/// Material `index` (in range) of the file, named by its name or "materials/<index>".
Material readGltfMaterial(const GltfFile& file, std::size_t index, GltfTextureCache& textures);

/// glTF's default material, for primitives without one: white-ish plastic, roughness 1, metal 1
/// as the specification's defaults say (a base colour of 1 and metallic and roughness factors
/// of 1).
Material defaultGltfMaterial();

/// The TEXCOORD set the material's textures read (the base colour's, else the first texture's);
/// a warning names a texture that reads another, since Versor meshes carry one set.
int gltfMaterialUvSet(const GltfFile& file, std::size_t index);

}  // namespace versor
