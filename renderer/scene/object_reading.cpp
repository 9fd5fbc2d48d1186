// Reading the "objects" array: which mesh each object places (loaded once per file or shape),
// the material of each of its slots, and its transform.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <system_error>
#include <vector>

#include <fmt/format.h>

#include "renderer/core/error.h"
#include "renderer/geometry/obj_error.h"
#include "renderer/geometry/obj_loader.h"
#include "renderer/geometry/shapes.h"
#include "renderer/geometry/tangent_generation.h"
#include "renderer/math/trs_transform.h"
#include "renderer/scene/nearest_name.h"
#include "renderer/scene/object_precision.h"
#include "renderer/scene/scene_reading.h"

namespace versor {

std::size_t findMaterial(const SceneReading& reading, const JsonNode& node) {
    const std::string& name = node.string();
    if (const auto found = reading.materialsByName.find(name); found != reading.materialsByName.end())
        return found->second;
    std::vector<std::string_view> names;
    for (const auto& entry : reading.materialsByName) names.push_back(entry.first);
    throw node.error(fmt::format("material \"{}\" does not exist; {}", name,
                                 names.empty() ? "the scene defines no \"materials\"" : nameHint(name, names)));
}

namespace {

// A texture an MTL material names, loaded once per file, with its -s, -o and -clamp options.
TextureMap textureMapOf(const ObjTexture& texture, ColorEncoding encoding, SceneReading& reading) {
    TextureMap map{loadTexture(reading, texture.file.string(), encoding), {}, {}};
    if (texture.clamp) map.sampling.wrapU = map.sampling.wrapV = TextureWrap::Clamp;
    // MTL scales and offsets (u, v) with v up; TextureTransform works on glTF's (u, 1 - v), where
    // the same map is a scale s and the offset (o_u, 1 - s_v - o_v).
    if (texture.scale != Vec2f{1, 1} || texture.offset != Vec2f{0, 0})
        map.transform = TextureTransform(Vec2{texture.offset.x, 1.0 - texture.scale.y - texture.offset.y}, 0.0,
                                         Vec2{texture.scale.x, texture.scale.y});
    return map;
}

// The texture an MTL statement names (map_Kd, map_Pr, ...), or none; an error names the
// material and the statement.
std::optional<TextureMap> mtlTexture(const std::optional<ObjTexture>& texture, const char* statement,
                                     ColorEncoding encoding, const ObjMaterial& mtl, SceneReading& reading,
                                     const JsonNode& meshNode) {
    if (!texture) return std::nullopt;
    try {
        return textureMapOf(*texture, encoding, reading);
    } catch (const Error& e) {
        throw meshNode.error(fmt::format("material \"{}\" ({}:{}): cannot use its {}: {}", mtl.name, mtl.file, mtl.line,
                                         statement, e.what()));
    }
}

// Whether every texel is grey (R = G = B): a height map, not a normal map's colours.
bool isGreyscale(const Texture& texture) {
    const MipLevel& full = texture.level(0);
    return std::all_of(full.texels.begin(), full.texels.end(), [](const Rgba& t) { return t.r == t.g && t.g == t.b; });
}

// Kd, clamped to a reflectance.
Rgb diffuseOf(const ObjMaterial& mtl) {
    return {std::min(mtl.diffuse.x, 1.0f), std::min(mtl.diffuse.y, 1.0f), std::min(mtl.diffuse.z, 1.0f)};
}

// The GGX roughness of a Phong exponent: Beckmann's alpha^2 = 2 / (Ns + 2) and roughness =
// sqrt(alpha) (alpha = roughness^2).
float roughnessOfShininess(float ns) { return std::sqrt(std::sqrt(2.0f / (std::max(ns, 0.0f) + 2.0f))); }

// The normal map of an MTL material: `norm`, or a `map_Bump` that holds colours (Blender writes
// its normal maps there), at the strength -bm; a greyscale map_Bump is a height map, which Versor
// does not render (said in a warning).
std::optional<NormalMap> mtlNormalMap(const ObjMaterial& mtl, SceneReading& reading, const JsonNode& meshNode) {
    if (mtl.normalMap)
        return NormalMap{*mtlTexture(mtl.normalMap, "norm", ColorEncoding::Linear, mtl, reading, meshNode),
                         mtl.normalMap->bumpMultiplier};
    std::optional<TextureMap> bump = mtlTexture(mtl.bumpMap, "map_Bump", ColorEncoding::Linear, mtl, reading, meshNode);
    if (!bump) return std::nullopt;
    if (isGreyscale(*bump->texture)) {
        meshNode.warn(
            fmt::format("material \"{}\" ({}:{}): its map_Bump {} is greyscale, a height map, which is not "
                        "supported (only normal maps are); it renders without it",
                        mtl.name, mtl.file, mtl.line, mtl.bumpMap->file.string()));
        return std::nullopt;
    }
    return NormalMap{*bump, mtl.bumpMap->bumpMultiplier};
}

// A principled material from Kd (base colour, map_Kd), Ks (the dielectric coat: its strength
// glTF's specular factor, its tint the specular colour), Ns or Pr (roughness; map_Pr), Pm
// (metallic; map_Pm), Ni, Pc and Pcr (clearcoat), Ke and map_Ke (emission), norm or map_Bump (a
// normal map), and d and map_d (alpha, blended).
PrincipledMaterial principledFromMtl(const ObjMaterial& mtl, SceneReading& reading, const JsonNode& meshNode) {
    const auto texture = [&](const std::optional<ObjTexture>& t, const char* statement, ColorEncoding encoding) {
        return mtlTexture(t, statement, encoding, mtl, reading, meshNode);
    };
    PrincipledMaterial principled;
    PrincipledParameters& p = principled.parameters;
    p.baseColor = diffuseOf(mtl);
    principled.baseColorTexture = texture(mtl.diffuseMap, "map_Kd", ColorEncoding::Srgb);
    principled.roughnessTexture = texture(mtl.roughnessMap, "map_Pr", ColorEncoding::Linear);
    principled.metallicTexture = texture(mtl.metallicMap, "map_Pm", ColorEncoding::Linear);
    // Beside its map a number is the map's factor, 1 when not given (as glTF's).
    p.metallic = std::clamp(mtl.metallic.value_or(principled.metallicTexture ? 1.0f : 0.0f), 0.0f, 1.0f);
    p.roughness = std::clamp(
        mtl.roughness.value_or(principled.roughnessTexture ? 1.0f : roughnessOfShininess(mtl.shininess)), 0.0f, 1.0f);
    p.ior = mtl.ior > 1.0f ? mtl.ior : 1.5f;
    const float strength = std::max({mtl.specular.x, mtl.specular.y, mtl.specular.z});
    if (strength > 0.0f) {
        p.specular = std::min(strength, 1.0f);
        p.specularColor = mtl.specular * (1.0f / strength);
    }
    p.clearcoat = std::clamp(mtl.clearcoat.value_or(0.0f), 0.0f, 1.0f);
    p.clearcoatRoughness = std::clamp(mtl.clearcoatRoughness.value_or(0.0f), 0.0f, 1.0f);
    // Ke, times map_Ke where there is one (Ke white beside it when not given).
    std::optional<TextureMap> emissionMap = texture(mtl.emissionMap, "map_Ke", ColorEncoding::Srgb);
    const Rgb emission = emissionMap && isBlack(mtl.emission) ? Rgb{1, 1, 1} : mtl.emission;
    if (!isBlack(emission)) {
        principled.emission = EmissiveMaterial{emission, false};
        principled.emissionTexture = std::move(emissionMap);
    }
    principled.normalMap = mtlNormalMap(mtl, reading, meshNode);
    // d is opacity (Blender reads it as alpha): blended, times map_d's first channel. Not on an
    // emitter: light sampling would still find the parts cut away (scenes/README.md).
    if (mtl.dissolve < 1.0f || mtl.alphaMap) {
        if (principled.emission) {
            meshNode.warn(
                fmt::format("material \"{}\" ({}:{}): it emits (Ke or map_Ke), so its d and map_d are "
                            "ignored: an emitter is opaque",
                            mtl.name, mtl.file, mtl.line));
        } else {
            principled.coverage.alphaTexture = texture(mtl.alphaMap, "map_d", ColorEncoding::Linear);
            principled.coverage.alphaMode = AlphaMode::Blend;
            principled.coverage.alpha = std::clamp(mtl.dissolve, 0.0f, 1.0f);
        }
    }
    return principled;
}

// How an MTL material maps onto Versor's models; the rules are listed in scenes/README.md.
Material materialFromMtl(const ObjMaterial& mtl, const std::string& meshName, SceneReading& reading,
                         const JsonNode& meshNode) {
    Material material;
    material.name = meshName + ":" + mtl.name;
    // Illumination models 4, 6, 7 and 9 are the MTL standard's glass and refraction models.
    const bool glass = mtl.illum == 4 || mtl.illum == 6 || mtl.illum == 7 || mtl.illum == 9;
    const bool pbr = mtl.roughness || mtl.metallic || mtl.clearcoat || mtl.clearcoatRoughness || mtl.roughnessMap ||
                     mtl.metallicMap || mtl.normalMap || mtl.bumpMap;
    const bool specular = !isBlack(mtl.specular), diffuse = !isBlack(mtl.diffuse) || mtl.diffuseMap.has_value();
    const bool emits = !isBlack(mtl.emission) || mtl.emissionMap;
    const bool seeThrough = mtl.dissolve < 1.0f || mtl.alphaMap;
    if (glass && !emits) {
        if (mtl.roughness) {
            // Rough glass: the principled material's transmission, clear (Kd is no tint here).
            PrincipledMaterial principled = principledFromMtl(mtl, reading, meshNode);
            principled.parameters.baseColor = {1, 1, 1};
            principled.baseColorTexture.reset();
            principled.parameters.transmission = 1.0f;
            principled.coverage = {};
            material.model = std::move(principled);
        } else {
            material.model = DielectricMaterial{mtl.ior > 1.0f ? mtl.ior : 1.5f};
        }
    } else if (emits && !diffuse && !specular && !pbr && !seeThrough && !mtl.emissionMap) {
        material.model = EmissiveMaterial{mtl.emission, false};
    } else if (!pbr && !emits && !seeThrough && specular && (!diffuse || mtl.illum == 3)) {
        material.model = ConductorMaterial{mtl.specular, roughnessOfShininess(mtl.shininess)};
    } else if (pbr || specular || emits || seeThrough) {
        material.model = principledFromMtl(mtl, reading, meshNode);
    } else {
        material.model = DiffuseMaterial{
            diffuseOf(mtl), mtlTexture(mtl.diffuseMap, "map_Kd", ColorEncoding::Srgb, mtl, reading, meshNode)};
    }
    // PBR extension keys Versor has no lobe for: said once per material, not silently dropped.
    for (const auto& [given, key] : {std::pair{mtl.sheen, "Ps (sheen)"}, std::pair{mtl.anisotropy, "aniso"}})
        if (given.value_or(0.0f) != 0.0f)
            meshNode.warn(fmt::format("material \"{}\" ({}:{}): {} is not supported; it renders without it", mtl.name,
                                      mtl.file, mtl.line, key));
    return material;
}

// The mesh an object's "mesh" or "shape" key names, loaded once per source.
std::size_t readMesh(SceneReading& reading, const JsonNode& object) {
    const bool hasMesh = object.has("mesh"), hasShape = object.has("shape");
    if (hasMesh == hasShape) throw object.error("an object needs exactly one of \"mesh\" (an OBJ file) and \"shape\"");
    Scene& scene = reading.scene;
    const JsonNode source = object.required(hasMesh ? "mesh" : "shape");
    std::string key;
    if (hasShape) {
        key = std::string("shape:") + source.string();
        enum class Shape { Sphere, Box, Rectangle, Disk };
        const Shape shape = source.enumeration<Shape>(
            {{"sphere", Shape::Sphere}, {"box", Shape::Box}, {"rectangle", Shape::Rectangle}, {"disk", Shape::Disk}});
        if (const auto found = reading.meshesBySource.find(key); found != reading.meshesBySource.end())
            return found->second;
        MeshAsset asset;
        asset.source = source.string();
        asset.mesh = shape == Shape::Sphere      ? makeSphere()
                     : shape == Shape::Box       ? makeBox()
                     : shape == Shape::Rectangle ? makeRectangle()
                                                 : makeDisk();
        asset.slotMaterials.assign(std::max<std::size_t>(1, asset.mesh.materialSlotNames.size()), std::nullopt);
        reading.meshesBySource.emplace(key, scene.meshes.size());
        scene.meshes.push_back(std::move(asset));
        return scene.meshes.size() - 1;
    }

    const std::filesystem::path path = reading.resolve(source.string());
    std::error_code canonicalError;
    key = std::filesystem::weakly_canonical(path, canonicalError).string();
    // A path the OS refuses (a name too long): loadObj says why, at the mesh's place in the scene.
    if (canonicalError) key = path.string();
    if (const auto found = reading.meshesBySource.find(key); found != reading.meshesBySource.end())
        return found->second;
    ObjFile obj;
    try {
        obj = loadObj(path);
    } catch (const ObjError& e) {
        throw source.error(fmt::format("cannot load mesh: {}", e.clause()));
    } catch (const Error& e) {
        throw source.error(fmt::format("cannot load mesh: {}", e.what()));
    }
    MeshAsset asset;
    asset.source = path.string();
    scene.inputFiles.push_back(path.string());
    for (const ObjMaterial& mtl : obj.materials)
        if (std::find(scene.inputFiles.begin(), scene.inputFiles.end(), mtl.file) == scene.inputFiles.end())
            scene.inputFiles.push_back(mtl.file);
    // Each slot takes the MTL material of its usemtl name, when the libraries define it.
    const std::size_t slotCount = std::max<std::size_t>(1, obj.mesh.materialSlotNames.size());
    asset.slotMaterials.assign(slotCount, std::nullopt);
    for (std::size_t slot = 0; slot < obj.mesh.materialSlotNames.size(); ++slot) {
        for (const ObjMaterial& mtl : obj.materials) {
            if (mtl.name != obj.mesh.materialSlotNames[slot]) continue;
            asset.slotMaterials[slot] = scene.materials.size();
            scene.materials.push_back(materialFromMtl(mtl, source.string(), reading, source));
            break;
        }
    }
    asset.mesh = std::move(obj.mesh);
    reading.meshesBySource.emplace(key, scene.meshes.size());
    scene.meshes.push_back(std::move(asset));
    return scene.meshes.size() - 1;
}

// The material of every slot: "material" for all of them, "materials" per slot name, else the
// OBJ's own MTL material.
std::vector<std::size_t> readSlotMaterials(SceneReading& reading, const JsonNode& object, const MeshAsset& mesh) {
    const std::vector<std::string>& slotNames = mesh.mesh.materialSlotNames;
    std::vector<std::optional<std::size_t>> slots = mesh.slotMaterials;
    if (const auto all = object.optional("material")) {
        const std::size_t material = findMaterial(reading, *all);
        for (auto& slot : slots) slot = material;
    }
    if (const auto perSlot = object.optional("materials")) {
        std::vector<std::string_view> names(slotNames.begin(), slotNames.end());
        for (const JsonNode entry : perSlot->members()) {
            const auto slot = std::find(slotNames.begin(), slotNames.end(), *entry.key());
            if (slot == slotNames.end())
                throw entry.keyError(
                    fmt::format("the mesh has no material slot \"{}\"; {}", *entry.key(),
                                names.empty() ? "it has no usemtl names" : nameHint(*entry.key(), names)));
            slots[std::size_t(slot - slotNames.begin())] = findMaterial(reading, entry);
        }
    }
    std::vector<std::size_t> resolved;
    for (std::size_t i = 0; i < slots.size(); ++i) {
        if (!slots[i]) {
            const std::string slotName = i < slotNames.size() && !slotNames[i].empty() ? slotNames[i] : "(default)";
            throw object.error(
                fmt::format("no material for the mesh's slot \"{}\": give \"material\", or \"materials\" "
                            "by slot name, or define it in the OBJ's MTL file",
                            slotName));
        }
        resolved.push_back(*slots[i]);
    }
    return resolved;
}

// Generates the tangents of the object's mesh (once, whatever objects share it) if a material
// it shows has a normal map, which needs them; a mesh without uvs cannot have any.
void giveTangentsForNormalMaps(SceneReading& reading, const JsonNode& object, const SceneObject& placed) {
    TriangleMesh& mesh = reading.scene.meshes[placed.mesh].mesh;
    const auto mapsNormals = [&](std::size_t material) { return reading.scene.materials[material].normalMap(); };
    if (!mesh.tangents.empty() || std::none_of(placed.slotMaterials.begin(), placed.slotMaterials.end(), mapsNormals))
        return;
    std::vector<bool> slotUsed(placed.slotMaterials.size(), false);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) slotUsed[mesh.materialSlot(t)] = true;
    for (std::size_t slot = 0; slot < placed.slotMaterials.size(); ++slot) {
        const Material& material = reading.scene.materials[placed.slotMaterials[slot]];
        if (!slotUsed[slot] || !material.normalMap()) continue;
        if (mesh.uvs.empty())
            throw object.error(
                fmt::format("material \"{}\" has a \"normal_map\", which needs texture coordinates, "
                            "but mesh \"{}\" has none (an OBJ's vt lines)",
                            material.name, mesh.name));
        generateTangents(mesh);
        return;
    }
}

// Warns, at the object, when float precision across it is too low where the scene puts it at
// some frame (object_precision.h); sampled at five frames over an animation.
void warnIfImprecise(const SceneReading& reading, const JsonNode& object, const SceneObject& placed,
                     const Bounds3f& objectBounds) {
    if (objectBounds.isEmpty()) return;
    const AnimationSettings& animation = reading.scene.animation;
    const int samples = placed.worldFromObject.isConstant() ? 1 : 5;
    double fewest = std::numeric_limits<double>::infinity();
    for (int i = 0; i < samples; ++i) {
        const double frame =
            animation.firstFrame +
            (samples == 1 ? 0.0 : double(animation.lastFrame - animation.firstFrame) * i / double(samples - 1));
        fewest = std::min(fewest, precisionBitsAcross(objectBounds, toMatrix(placed.worldFromObject.at(frame))));
    }
    if (fewest < kMinPrecisionBits)
        object.warn(
            fmt::format("\"{}\" keeps only {:.1f} bits of float precision across it (fewer than {:g}): it is "
                        "small for its distance from the origin, and will render with jagged facets and "
                        "speckles; move the scene's origin near it (scenes/README.md, \"Precision\")",
                        placed.name, std::max(fewest, 0.0), kMinPrecisionBits));
}

// A camera ray that hits a shadow catcher sees what lies behind it, never its light: an emitting
// catcher would be a light the camera cannot see, which is refused rather than guessed at.
void requireNoEmitter(const SceneReading& reading, const JsonNode& catcher, const SceneObject& placed) {
    if (!placed.shadowCatcher) return;
    for (const std::size_t material : placed.slotMaterials)
        if (reading.scene.materials[material].emissive())
            throw catcher.error(
                fmt::format("\"{}\" is a shadow catcher and cannot emit light, but its material \"{}\" does; give it a "
                            "material that only reflects",
                            placed.name, reading.scene.materials[material].name));
}

}  // namespace

void readObjects(SceneReading& reading, const JsonNode& objects) {
    // Each mesh's object-space bounds, computed once however many objects place it.
    std::vector<std::optional<Bounds3f>> meshBounds(reading.scene.meshes.size());
    std::size_t index = 0;
    for (const JsonNode object : objects.elements()) {
        if (!object.isObject())
            throw object.expected("an object such as {\"shape\": \"sphere\", \"material\": \"white\"}");
        if (object.has("gltf")) {
            readGltfObject(reading, object, index++);
            continue;
        }
        object.allowKeys({"name", "mesh", "shape", "material", "materials", "translation", "rotation", "scale", "pivot",
                          "orientation", "spin", "keyframes", "interpolation", "path", "shadow_catcher"});
        SceneObject placed;
        placed.mesh = readMesh(reading, object);
        placed.name = object.has("name") ? object.required("name").string() : fmt::format("objects/{}", index);
        placed.slotMaterials = readSlotMaterials(reading, object, reading.scene.meshes[placed.mesh]);
        if (const auto catcher = object.optional("shadow_catcher")) {
            placed.shadowCatcher = catcher->boolean();
            if (placed.shadowCatcher) reading.scene.output.aovs.shadowCatcher = true;
            requireNoEmitter(reading, *catcher, placed);
        }
        giveTangentsForNormalMaps(reading, object, placed);
        placed.worldFromObject = readObjectTransform(reading, object);
        if (meshBounds.size() <= placed.mesh) meshBounds.resize(placed.mesh + 1);
        if (!meshBounds[placed.mesh]) meshBounds[placed.mesh] = bounds(reading.scene.meshes[placed.mesh].mesh);
        warnIfImprecise(reading, object, placed, *meshBounds[placed.mesh]);
        reading.scene.objects.push_back(std::move(placed));
        ++index;
    }
}

}  // namespace versor
