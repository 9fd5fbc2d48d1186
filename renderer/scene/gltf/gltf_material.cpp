#include "renderer/scene/gltf/gltf_material.h"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "renderer/image/srgb.h"

namespace versor {
namespace {

// Reads a material's numbers and textures, each error or warning at its JSON pointer.
struct MaterialReading {
    const GltfFile& file;
    GltfTextureCache& textures;
    std::string pointer;  // "/materials/3"

    double number(const tinygltf::Value& object, const std::string& key, double fallback, double min, double max,
                  const std::string& where) const {
        if (!object.Has(key)) return fallback;
        const tinygltf::Value& value = object.Get(key);
        const double n = value.IsNumber() ? value.GetNumberAsDouble() : std::nan("");
        if (!(n >= min && n <= max))
            throw file.error(where + "/" + key, fmt::format("expected a number from {} to {}", min, max));
        return n;
    }

    double factor(double value, double min, double max, const std::string& where) const {
        if (!(value >= min && value <= max))
            throw file.error(where, fmt::format("expected a number from {} to {}, found {}", min, max, value));
        return value;
    }

    Rgb color(const std::vector<double>& values, std::size_t size, const std::string& where) const {
        if (values.size() != size)
            throw file.error(where, fmt::format("expected {} numbers, found {}", size, values.size()));
        for (std::size_t i = 0; i < size; ++i) factor(values[i], 0.0, 1.0, where);
        return {float(values[0]), float(values[1]), float(values[2])};
    }

    std::shared_ptr<const Texture> imageTexture(int imageIndex, ColorEncoding encoding,
                                                const std::string& where) const {
        const auto key = std::pair{imageIndex, encoding};
        if (const auto found = textures.find(key); found != textures.end()) return found->second;
        const tinygltf::Image& source = file.model().images[std::size_t(imageIndex)];
        const std::size_t channels = std::size_t(source.component);
        const std::size_t bytesPerValue = source.bits == 16 ? 2 : 1;
        if (source.width <= 0 || source.height <= 0 || channels < 1 || channels > 4 ||
            (source.bits != 8 && source.bits != 16) ||
            source.image.size() != std::size_t(source.width) * std::size_t(source.height) * channels * bytesPerValue)
            throw file.error(where, fmt::format("image {} could not be decoded into pixels", imageIndex));
        static const std::vector<std::vector<std::string>> names = {
            {"Y"}, {"Y", "A"}, {"R", "G", "B"}, {"R", "G", "B", "A"}};
        Image image(source.width, source.height, names[channels - 1]);
        const bool hasAlpha = channels == 2 || channels == 4;
        const double maxCode = source.bits == 16 ? 65535.0 : 255.0;
        std::span<float> pixels = image.data();
        for (std::size_t i = 0; i < pixels.size(); ++i) {
            const unsigned code = bytesPerValue == 2
                                      ? unsigned(source.image[2 * i]) | unsigned(source.image[2 * i + 1]) << 8
                                      : unsigned(source.image[i]);
            const double value = code / maxCode;
            const bool alpha = hasAlpha && i % channels == channels - 1;
            pixels[i] = float(encoding == ColorEncoding::Srgb && !alpha ? srgbToLinear(value) : value);
        }
        auto texture = std::make_shared<const Texture>(std::move(image));
        textures.emplace(key, texture);
        return texture;
    }

    // A texture reference (baseColorTexture, normalTexture, ...) at `where`, its texture, sampler
    // and KHR_texture_transform.
    TextureMap textureMap(int textureIndex, const tinygltf::ExtensionMap& extensions, ColorEncoding encoding,
                          const std::string& where) const {
        const tinygltf::Model& model = file.model();
        if (textureIndex < 0 || std::size_t(textureIndex) >= model.textures.size())
            throw file.error(where + "/index",
                             fmt::format("expected the index of one of the file's {} textures, found {}",
                                         model.textures.size(), textureIndex));
        const tinygltf::Texture& texture = model.textures[std::size_t(textureIndex)];
        const std::string texturePath = fmt::format("/textures/{}", textureIndex);
        if (texture.source < 0 || std::size_t(texture.source) >= model.images.size())
            throw file.error(texturePath + "/source",
                             texture.source < 0 && !texture.extensions.empty()
                                 ? fmt::format("the texture's image is given only by extension {}, which Versor does "
                                               "not read (KTX2 and WebP images are not supported)",
                                               texture.extensions.begin()->first)
                                 : fmt::format("expected the index of one of the file's {} images, found {}",
                                               model.images.size(), texture.source));
        TextureMap map{imageTexture(texture.source, encoding, texturePath + "/source"), {}, {}};
        if (texture.sampler >= 0) {
            if (std::size_t(texture.sampler) >= model.samplers.size())
                throw file.error(texturePath + "/sampler",
                                 fmt::format("expected the index of one of the file's {} samplers, found {}",
                                             model.samplers.size(), texture.sampler));
            const tinygltf::Sampler& sampler = model.samplers[std::size_t(texture.sampler)];
            const auto wrap = [](int mode) {
                if (mode == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE) return TextureWrap::Clamp;
                if (mode == TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT) return TextureWrap::Mirror;
                return TextureWrap::Repeat;
            };
            map.sampling.wrapU = wrap(sampler.wrapS);
            map.sampling.wrapV = wrap(sampler.wrapT);
            // NEAREST and LINEAR minification read the full-size image; the mipmapped modes and
            // no filter at all, the default, filter through the mip pyramid.
            if (sampler.minFilter == TINYGLTF_TEXTURE_FILTER_NEAREST) map.sampling.filter = TextureFilter::Nearest;
            if (sampler.minFilter == TINYGLTF_TEXTURE_FILTER_LINEAR) map.sampling.filter = TextureFilter::Bilinear;
        }
        if (const auto found = extensions.find("KHR_texture_transform"); found != extensions.end()) {
            const tinygltf::Value& transform = found->second;
            const std::string at = where + "/extensions/KHR_texture_transform";
            const auto pair = [&](const char* key, double fallback) {
                if (!transform.Has(key)) return Vec2{fallback, fallback};
                const tinygltf::Value& value = transform.Get(key);
                if (!value.IsArray() || value.ArrayLen() != 2 || !value.Get(0).IsNumber() || !value.Get(1).IsNumber())
                    throw file.error(at + "/" + key, "expected an array of 2 numbers");
                return Vec2{value.Get(0).GetNumberAsDouble(), value.Get(1).GetNumberAsDouble()};
            };
            const double radians = number(transform, "rotation", 0.0, -1e6, 1e6, at);
            map.transform =
                TextureTransform(pair("offset", 0.0), radians * 180.0 / std::numbers::pi, pair("scale", 1.0));
        }
        return map;
    }

    // The KHR_materials_* extension `name` of the material, or nullptr.
    const tinygltf::Value* extension(const tinygltf::Material& material, const char* name) const {
        const auto found = material.extensions.find(name);
        return found == material.extensions.end() ? nullptr : &found->second;
    }

    void warnTexturesIgnored(const tinygltf::Value& extension, const std::string& name,
                             std::initializer_list<const char*> keys) const {
        for (const char* key : keys)
            if (extension.Has(key))
                file.warn(pointer + "/extensions/" + name + "/" + key,
                          fmt::format("{} is not supported yet; the factor is used alone", key));
    }
};

constexpr std::string_view kSupportedExtensions[] = {"KHR_materials_emissive_strength", "KHR_materials_ior",
                                                     "KHR_materials_specular",          "KHR_materials_transmission",
                                                     "KHR_materials_clearcoat",         "KHR_materials_unlit"};

}  // namespace

Material defaultGltfMaterial() {
    PrincipledMaterial principled;
    principled.parameters.baseColor = {1, 1, 1};
    principled.parameters.metallic = 1.0f;
    principled.parameters.roughness = 1.0f;
    principled.coverage.doubleSided = false;
    return {"glTF default material", principled};
}

int gltfMaterialUvSet(const GltfFile& file, std::size_t index) {
    const tinygltf::Material& material = file.model().materials[index];
    const tinygltf::PbrMetallicRoughness& pbr = material.pbrMetallicRoughness;
    const std::pair<const char*, const tinygltf::TextureInfo*> uses[] = {
        {"pbrMetallicRoughness/baseColorTexture", &pbr.baseColorTexture},
        {"pbrMetallicRoughness/metallicRoughnessTexture", &pbr.metallicRoughnessTexture},
        {"emissiveTexture", &material.emissiveTexture}};
    std::optional<int> chosen;
    const auto consider = [&](const char* use, int textureIndex, int texCoord) {
        if (textureIndex < 0) return;
        if (!chosen) chosen = texCoord;
        if (texCoord != *chosen)
            file.warn(fmt::format("/materials/{}/{}/texCoord", index, use),
                      fmt::format("this texture reads TEXCOORD_{} but the material's others read TEXCOORD_{}; Versor "
                                  "meshes carry one set, so it reads TEXCOORD_{} too",
                                  texCoord, *chosen, *chosen));
    };
    for (const auto& [use, info] : uses) consider(use, info->index, info->texCoord);
    consider("normalTexture", material.normalTexture.index, material.normalTexture.texCoord);
    return chosen.value_or(0);
}

Material readGltfMaterial(const GltfFile& file, std::size_t index, GltfTextureCache& textures) {
    const tinygltf::Material& material = file.model().materials[index];
    const MaterialReading reading{file, textures, fmt::format("/materials/{}", index)};
    const std::string& at = reading.pointer;
    const std::string name = material.name.empty() ? fmt::format("materials/{}", index) : material.name;
    for (const auto& [extensionName, value] : material.extensions)
        if (std::find(std::begin(kSupportedExtensions), std::end(kSupportedExtensions), extensionName) ==
            std::end(kSupportedExtensions))
            file.warn(at + "/extensions/" + extensionName,
                      fmt::format("{} is not supported; it is ignored", extensionName));

    const tinygltf::PbrMetallicRoughness& pbr = material.pbrMetallicRoughness;
    const std::string pbrAt = at + "/pbrMetallicRoughness";
    const Rgb baseColor = reading.color(pbr.baseColorFactor, 4, pbrAt + "/baseColorFactor");
    const double alpha = pbr.baseColorFactor[3];

    // KHR_materials_unlit: the surface shows its base colour whatever the light, which for a
    // path tracer is an emitter of that radiance (and lights what is near it).
    if (reading.extension(material, "KHR_materials_unlit")) {
        if (pbr.baseColorTexture.index >= 0)
            file.warn(pbrAt + "/baseColorTexture", "an unlit material's texture is not supported; its factor is used");
        return {name, EmissiveMaterial{baseColor, material.doubleSided}};
    }

    PrincipledMaterial principled;
    PrincipledParameters& p = principled.parameters;
    p.baseColor = baseColor;
    p.metallic = float(reading.factor(pbr.metallicFactor, 0.0, 1.0, pbrAt + "/metallicFactor"));
    p.roughness = float(reading.factor(pbr.roughnessFactor, 0.0, 1.0, pbrAt + "/roughnessFactor"));
    if (pbr.baseColorTexture.index >= 0) {
        principled.baseColorTexture = reading.textureMap(pbr.baseColorTexture.index, pbr.baseColorTexture.extensions,
                                                         ColorEncoding::Srgb, pbrAt + "/baseColorTexture");
        principled.baseColorTextureFactor = baseColor;
    }
    if (pbr.metallicRoughnessTexture.index >= 0)
        principled.metallicRoughnessTexture =
            reading.textureMap(pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.extensions,
                               ColorEncoding::Linear, pbrAt + "/metallicRoughnessTexture");
    if (material.normalTexture.index >= 0) {
        principled.normalMap =
            NormalMap{reading.textureMap(material.normalTexture.index, material.normalTexture.extensions,
                                         ColorEncoding::Linear, at + "/normalTexture"),
                      float(material.normalTexture.scale)};
    }

    Rgb emission =
        material.emissiveFactor.empty() ? Rgb{} : reading.color(material.emissiveFactor, 3, at + "/emissiveFactor");
    if (const tinygltf::Value* strength = reading.extension(material, "KHR_materials_emissive_strength"))
        emission *= float(reading.number(*strength, "emissiveStrength", 1.0, 0.0, 1e9,
                                         at + "/extensions/KHR_materials_emissive_strength"));
    if (!isBlack(emission)) {
        principled.emission = EmissiveMaterial{emission, false};
        if (material.emissiveTexture.index >= 0)
            principled.emissionTexture =
                reading.textureMap(material.emissiveTexture.index, material.emissiveTexture.extensions,
                                   ColorEncoding::Srgb, at + "/emissiveTexture");
    }
    if (const tinygltf::Value* ior = reading.extension(material, "KHR_materials_ior"))
        p.ior = float(reading.number(*ior, "ior", 1.5, 1.0, 4.0, at + "/extensions/KHR_materials_ior"));
    if (const tinygltf::Value* specular = reading.extension(material, "KHR_materials_specular")) {
        const std::string where = at + "/extensions/KHR_materials_specular";
        p.specular = float(reading.number(*specular, "specularFactor", 1.0, 0.0, 1.0, where));
        if (specular->Has("specularColorFactor")) {
            const tinygltf::Value& value = specular->Get("specularColorFactor");
            std::vector<double> numbers;
            for (std::size_t i = 0; value.IsArray() && i < value.ArrayLen(); ++i)
                numbers.push_back(value.Get(int(i)).IsNumber() ? value.Get(int(i)).GetNumberAsDouble() : std::nan(""));
            if (numbers.size() != 3 || !std::all_of(numbers.begin(), numbers.end(), [](double n) { return n >= 0; }))
                throw file.error(where + "/specularColorFactor", "expected an array of 3 numbers of 0 or more");
            p.specularColor = {float(numbers[0]), float(numbers[1]), float(numbers[2])};
        }
        reading.warnTexturesIgnored(*specular, "KHR_materials_specular", {"specularTexture", "specularColorTexture"});
    }
    if (const tinygltf::Value* transmission = reading.extension(material, "KHR_materials_transmission")) {
        const std::string where = at + "/extensions/KHR_materials_transmission";
        p.transmission = float(reading.number(*transmission, "transmissionFactor", 0.0, 0.0, 1.0, where));
        reading.warnTexturesIgnored(*transmission, "KHR_materials_transmission", {"transmissionTexture"});
    }
    if (const tinygltf::Value* clearcoat = reading.extension(material, "KHR_materials_clearcoat")) {
        const std::string where = at + "/extensions/KHR_materials_clearcoat";
        p.clearcoat = float(reading.number(*clearcoat, "clearcoatFactor", 0.0, 0.0, 1.0, where));
        p.clearcoatRoughness = float(reading.number(*clearcoat, "clearcoatRoughnessFactor", 0.0, 0.0, 1.0, where));
        reading.warnTexturesIgnored(*clearcoat, "KHR_materials_clearcoat",
                                    {"clearcoatTexture", "clearcoatRoughnessTexture", "clearcoatNormalTexture"});
    }

    SurfaceCoverage& coverage = principled.coverage;
    coverage.doubleSided = material.doubleSided;
    if (material.alphaMode == "MASK") {
        coverage.alphaMode = AlphaMode::Mask;
        coverage.alphaCutoff = float(reading.factor(material.alphaCutoff, 0.0, 1.0, at + "/alphaCutoff"));
    } else if (material.alphaMode == "BLEND") {
        coverage.alphaMode = AlphaMode::Blend;
    } else if (material.alphaMode != "OPAQUE" && !material.alphaMode.empty()) {
        throw file.error(at + "/alphaMode",
                         fmt::format("expected \"OPAQUE\", \"MASK\" or \"BLEND\", found \"{}\"", material.alphaMode));
    }
    coverage.alpha = float(alpha);
    // Next-event estimation samples an emitter's whole triangles, so a cut-away part would
    // still send its light that way (the scene format refuses it; here the file is kept).
    if (principled.emission && coverage.alphaMode != AlphaMode::Opaque) {
        file.warn(at + "/alphaMode",
                  fmt::format("an emitting material is rendered opaque; its alphaMode \"{}\" is ignored",
                              material.alphaMode));
        coverage.alphaMode = AlphaMode::Opaque;
        coverage.alpha = 1.0f;
    }
    if (coverage.alphaMode == AlphaMode::Opaque) coverage.alpha = 1.0f;
    return {name, principled};
}

}  // namespace versor
