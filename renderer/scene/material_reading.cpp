// Reading the "materials" object and the textures its materials name.
#include <algorithm>
#include <tuple>
#include <utility>

#include <fmt/format.h>

#include "renderer/core/error.h"
#include "renderer/image/image_reader.h"
#include "renderer/scene/scene_reading.h"

namespace versor {

namespace {

// glTF's alphaMode, alpha (baseColorFactor's fourth number), alphaCutoff and doubleSided; but
// double_sided defaults to true, the two-sided shading every Versor material has always had.
// A key that would do nothing in the mode given is an error rather than silently ignored.
SurfaceCoverage readCoverage(const JsonNode& node, bool emits) {
    SurfaceCoverage coverage;
    if (const auto mode = node.optional("alpha_mode"))
        coverage.alphaMode = mode->enumeration<AlphaMode>(
            {{"opaque", AlphaMode::Opaque}, {"mask", AlphaMode::Mask}, {"blend", AlphaMode::Blend}});
    if (const auto alpha = node.optional("alpha")) {
        if (coverage.alphaMode == AlphaMode::Opaque)
            throw alpha->keyError(
                "\"alpha\" needs \"alpha_mode\": \"mask\" or \"blend\" (an opaque surface ignores it)");
        coverage.alpha = static_cast<float>(alpha->number(0.0, 1.0));
    }
    if (const auto cutoff = node.optional("alpha_cutoff")) {
        if (coverage.alphaMode != AlphaMode::Mask)
            throw cutoff->keyError("\"alpha_cutoff\" needs \"alpha_mode\": \"mask\"");
        coverage.alphaCutoff = static_cast<float>(cutoff->number(0.0, 1.0));
    }
    // Next-event estimation samples an emitter's whole triangles, so the light of a cut-away
    // or passed-through part would still arrive that way: a bias, refused rather than hidden.
    if (emits && coverage.alphaMode != AlphaMode::Opaque)
        throw node.required("alpha_mode").error("an emitting material (\"emission\") must be \"opaque\"");
    if (const auto doubleSided = node.optional("double_sided")) coverage.doubleSided = doubleSided->boolean();
    return coverage;
}

// glTF's metallic-roughness parameters, each optional with glTF's default.
PrincipledMaterial readPrincipled(SceneReading& reading, const JsonNode& node) {
    node.allowKeys({"type",
                    "base_color",
                    "base_color_texture",
                    "metallic",
                    "roughness",
                    "ior",
                    "specular",
                    "specular_color",
                    "emission",
                    "emission_strength",
                    "metallic_roughness_texture",
                    "emission_texture",
                    "normal_map",
                    "normal_scale",
                    "alpha",
                    "alpha_mode",
                    "alpha_cutoff",
                    "double_sided",
                    "roughness_texture",
                    "metallic_texture",
                    "transmission",
                    "clearcoat",
                    "clearcoat_roughness"});
    if (node.has("base_color") && node.has("base_color_texture"))
        throw node.required("base_color_texture").keyError("give \"base_color\" or \"base_color_texture\", not both");
    PrincipledMaterial principled;
    PrincipledParameters& p = principled.parameters;
    if (const auto color = node.optional("base_color")) p.baseColor = readColor(*color, true);
    if (const auto texture = node.optional("base_color_texture"))
        principled.baseColorTexture = readTextureMap(reading, *texture, ColorEncoding::Srgb);
    const auto unit = [&](const char* key, float& value) {
        if (const auto n = node.optional(key)) value = static_cast<float>(n->number(0.0, 1.0));
    };
    // With glTF's metallicRoughnessTexture, metallic and roughness are factors of its B and G
    // channels, which default (as glTF's do) to 1: the texture's values as they are.
    if (const auto texture = node.optional("metallic_roughness_texture")) {
        principled.metallicRoughnessTexture = readTextureMap(reading, *texture, ColorEncoding::Linear);
        p.metallic = p.roughness = 1.0f;
    }
    // Separate maps (Substance's, MTL's map_Pr and map_Pm): the first channel of each, its
    // factor defaulting to 1 as well. One packed map or separate ones, not both.
    for (const auto& [key, texture, factor] :
         {std::tuple{"roughness_texture", &principled.roughnessTexture, &p.roughness},
          std::tuple{"metallic_texture", &principled.metallicTexture, &p.metallic}}) {
        const auto map = node.optional(key);
        if (!map) continue;
        if (principled.metallicRoughnessTexture)
            throw map->keyError(fmt::format("give \"metallic_roughness_texture\" or \"{}\", not both", key));
        *texture = readTextureMap(reading, *map, ColorEncoding::Linear);
        *factor = 1.0f;
    }
    unit("metallic", p.metallic);
    unit("roughness", p.roughness);
    unit("specular", p.specular);
    unit("transmission", p.transmission);
    unit("clearcoat", p.clearcoat);
    unit("clearcoat_roughness", p.clearcoatRoughness);
    if (const auto ior = node.optional("ior")) p.ior = static_cast<float>(ior->number(1.0, 4.0));
    if (const auto color = node.optional("specular_color")) p.specularColor = readColor(*color, false);
    // glTF's emissiveFactor (a colour in [0, 1]) times KHR_materials_emissive_strength, times
    // the emissive texture where there is one. With a texture the factor defaults to white (a
    // texture alone shows as it is); glTF's default, black, would hide it.
    std::optional<TextureMap> emissionTexture;
    if (const auto texture = node.optional("emission_texture"))
        emissionTexture = readTextureMap(reading, *texture, ColorEncoding::Srgb);
    Rgb emission = emissionTexture ? Rgb{1, 1, 1} : Rgb{};
    if (const auto color = node.optional("emission")) emission = readColor(*color, true);
    if (const auto strength = node.optional("emission_strength"))
        emission *= static_cast<float>(strength->number(0.0, 1e9));
    if (!isBlack(emission)) principled.emission = EmissiveMaterial{emission, false};
    if (principled.emission) principled.emissionTexture = std::move(emissionTexture);
    if (node.has("normal_scale") && !node.has("normal_map"))
        throw node.required("normal_scale").keyError("\"normal_scale\" scales a \"normal_map\", and there is none");
    if (const auto map = node.optional("normal_map")) {
        principled.normalMap = NormalMap{readTextureMap(reading, *map, ColorEncoding::Linear)};
        if (const auto scale = node.optional("normal_scale"))
            principled.normalMap->scale = static_cast<float>(scale->number(-1e3, 1e3));
    }
    principled.coverage = readCoverage(node, principled.emission.has_value());
    return principled;
}

Material readMaterial(SceneReading& reading, const JsonNode& node) {
    Material material;
    material.name = std::string(*node.key());
    enum class Type { Diffuse, Conductor, Dielectric, Principled, Emissive };
    const Type type = node.required("type").enumeration<Type>({{"diffuse", Type::Diffuse},
                                                               {"conductor", Type::Conductor},
                                                               {"dielectric", Type::Dielectric},
                                                               {"principled", Type::Principled},
                                                               {"emissive", Type::Emissive}});
    switch (type) {
        case Type::Diffuse: {
            node.allowKeys({"type", "albedo", "albedo_texture"});
            if (node.has("albedo") && node.has("albedo_texture"))
                throw node.required("albedo_texture").keyError("give \"albedo\" or \"albedo_texture\", not both");
            DiffuseMaterial diffuse;
            if (const auto albedo = node.optional("albedo")) diffuse.albedo = readColor(*albedo, true);
            if (const auto texture = node.optional("albedo_texture"))
                diffuse.albedoTexture = readTextureMap(reading, *texture, ColorEncoding::Srgb);
            material.model = diffuse;
            break;
        }
        case Type::Conductor: {
            node.allowKeys({"type", "color", "roughness"});
            ConductorMaterial conductor;
            if (const auto color = node.optional("color")) conductor.color = readColor(*color, true);
            if (const auto roughness = node.optional("roughness"))
                conductor.roughness = static_cast<float>(roughness->number(0.0, 1.0));
            material.model = conductor;
            break;
        }
        case Type::Dielectric: {
            node.allowKeys({"type", "ior"});
            DielectricMaterial dielectric;
            if (const auto ior = node.optional("ior")) dielectric.ior = static_cast<float>(ior->number(1.0, 4.0));
            material.model = dielectric;
            break;
        }
        case Type::Principled: material.model = readPrincipled(reading, node); break;
        case Type::Emissive: {
            node.allowKeys({"type", "radiance", "power", "two_sided"});
            EmissiveMaterial emissive;
            const std::optional<JsonNode> power = node.optional("power");
            if (power && node.has("radiance")) throw power->keyError("give either \"radiance\" or \"power\", not both");
            if (power) {
                // Resolved per object once the objects are read (resolveEmitterPower); this
                // material is about to be scene.materials' next one.
                const double w = power->isNumber() ? power->nonNegativeNumber() : 0.0;
                reading.emitterWatts[reading.scene.materials.size()] =
                    power->isNumber() ? Vec3{w, w, w} : Vec3(readColor(*power, false));
            } else {
                emissive.radiance = readColor(node.required("radiance"), false);
            }
            if (const auto twoSided = node.optional("two_sided")) emissive.twoSided = twoSided->boolean();
            material.model = emissive;
            break;
        }
    }
    return material;
}

}  // namespace

std::shared_ptr<const Texture> loadTexture(SceneReading& reading, const std::string& path, ColorEncoding encoding) {
    const auto key = std::pair(path, encoding);
    if (const auto found = reading.texturesByPath.find(key); found != reading.texturesByPath.end())
        return found->second;
    auto texture = std::make_shared<const Texture>(readImage(path, {encoding}));
    const bool readBefore =
        std::ranges::any_of(reading.texturesByPath, [&](const auto& t) { return t.first.first == path; });
    reading.texturesByPath.emplace(key, texture);
    if (!readBefore) reading.scene.inputFiles.push_back(path);
    return texture;
}

TextureMap readTextureMap(SceneReading& reading, const JsonNode& node, ColorEncoding encoding) {
    if (!node.isString() && !node.isObject())
        throw node.expected("a texture file name, or an object such as {\"file\": \"wood.png\", \"wrap\": \"clamp\"}");
    TextureMap map;
    const JsonNode file = node.isString() ? node : node.required("file");
    if (node.isObject()) {
        node.allowKeys({"file", "wrap", "filter", "offset", "rotation", "scale"});
        if (const auto wrap = node.optional("wrap")) {
            const auto modeOf = [](const JsonNode& mode) {
                return mode.enumeration<TextureWrap>(
                    {{"repeat", TextureWrap::Repeat}, {"clamp", TextureWrap::Clamp}, {"mirror", TextureWrap::Mirror}});
            };
            if (wrap->isArray()) {
                if (wrap->size() != 2)
                    throw wrap->expected("a wrap mode, or two [along u, along v], such as [\"repeat\", \"clamp\"]");
                map.sampling.wrapU = modeOf(wrap->element(0));
                map.sampling.wrapV = modeOf(wrap->element(1));
            } else {
                map.sampling.wrapU = map.sampling.wrapV = modeOf(*wrap);
            }
        }
        if (const auto filter = node.optional("filter"))
            map.sampling.filter = filter->enumeration<TextureFilter>({{"trilinear", TextureFilter::Trilinear},
                                                                      {"bilinear", TextureFilter::Bilinear},
                                                                      {"nearest", TextureFilter::Nearest}});
        const auto offset = node.optional("offset");
        const auto rotation = node.optional("rotation");
        const auto scale = node.optional("scale");
        Vec2 scaleFactors{1, 1};
        if (scale) {
            if (scale->isNumber())
                scaleFactors = {scale->number(), scale->number()};
            else
                scaleFactors = scale->vec2("a number or an array of 2 numbers [u, v]");
        }
        map.transform = TextureTransform(offset ? offset->vec2("an array of 2 numbers [u, v]") : Vec2{0, 0},
                                         rotation ? rotation->number() : 0.0, scaleFactors);
    }
    try {
        map.texture = loadTexture(reading, reading.resolve(file.string()).string(), encoding);
    } catch (const Error& e) {
        throw file.error(fmt::format("cannot use texture: {}", e.what()));
    }
    return map;
}

void readMaterials(SceneReading& reading, const JsonNode& materials) {
    for (const JsonNode node : materials.members()) {
        if (!node.isObject())
            throw node.expected("a material object such as {\"type\": \"diffuse\", \"albedo\": [0.8, 0.8, 0.8]}");
        reading.materialsByName.emplace(std::string(*node.key()), reading.scene.materials.size());
        reading.scene.materials.push_back(readMaterial(reading, node));
    }
}

}  // namespace versor
