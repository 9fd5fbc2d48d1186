#include "renderer/geometry/mtl_reader.h"

#include <array>
#include <map>
#include <sstream>

#include <fmt/format.h>
#include <tiny_obj_loader.h>

#include "renderer/core/warnings.h"
#include "renderer/geometry/obj_error.h"
#include "renderer/geometry/obj_text.h"

namespace versor {
namespace {

// What our pass learns about one newmtl block.
struct MtlBlock {
    std::string name;
    int line = 0;
    // Colours given as one number: Kd, Ks, Ke; MTL means grey, tinyobjloader reads (r, 0, 0).
    std::array<bool, 3> grey{};
    // Which of the PBR extension's numbers were given (tinyobjloader reads 0 when not).
    bool roughness = false, metallic = false, clearcoat = false, clearcoatRoughness = false, sheen = false,
         anisotropy = false;
};

// The PBR extension's numbers, and where a block records that the file gave one. tinyobjloader
// reads "Pc" as clearcoat_thickness.
const std::map<std::string_view, bool MtlBlock::*> kPbrNumbers = {
    {"Pr", &MtlBlock::roughness},           {"Pm", &MtlBlock::metallic}, {"Pc", &MtlBlock::clearcoat},
    {"Pcr", &MtlBlock::clearcoatRoughness}, {"Ps", &MtlBlock::sheen},    {"aniso", &MtlBlock::anisotropy}};

const std::map<std::string_view, int> kColourIndex = {{"Kd", 0}, {"Ks", 1}, {"Ke", 2}, {"Ka", -1}, {"Tf", -1}};

class MtlScanner {
public:
    explicit MtlScanner(const std::string& file) : m_file(file) {}

    std::vector<MtlBlock> run(std::string_view text) {
        forEachObjLine(text, [this](const ObjLine& line) { scanLine(line); });
        return std::move(m_blocks);
    }

private:
    [[noreturn]] void fail(const ObjLine& line, int column, std::string message) const {
        throw ObjError(objDiagnostic(m_file, line, column, std::move(message)));
    }

    void scanLine(const ObjLine& line) {
        if (line.tokens.empty()) return;
        const std::string_view keyword = line.tokens[0].text;
        if (keyword == "newmtl") {
            if (line.rest().empty()) fail(line, 0, "newmtl needs a material name");
            m_blocks.push_back({std::string(line.rest()), line.number});
        } else if (const auto colour = kColourIndex.find(keyword); colour != kColourIndex.end()) {
            const std::size_t n = numbers(line);
            if (n != 1 && n != 3)
                fail(line, 0, fmt::format("\"{}\" takes r g b (1 or 3 numbers), found {}", keyword, n));
            if (n == 1 && colour->second >= 0 && !m_blocks.empty()) m_blocks.back().grey[colour->second] = true;
        } else if (keyword == "Ns" || keyword == "Ni" || keyword == "d" || keyword == "Tr") {
            if (numbers(line) != 1) fail(line, 0, fmt::format("\"{}\" takes one number", keyword));
        } else if (const auto given = kPbrNumbers.find(keyword); given != kPbrNumbers.end()) {
            if (numbers(line) != 1) fail(line, 0, fmt::format("\"{}\" takes one number", keyword));
            if (!m_blocks.empty()) m_blocks.back().*(given->second) = true;
        } else if (keyword == "illum") {
            if (line.tokens.size() != 2 || !parseObjInteger(line.tokens[1].text))
                fail(line, line.tokens.size() > 1 ? line.tokens[1].column : 0, "\"illum\" takes one integer");
        }
    }

    // Checks that every argument is a finite number ("spectral" and "xyz" colours are not
    // supported) and returns how many there are.
    std::size_t numbers(const ObjLine& line) const {
        for (std::size_t i = 1; i < line.tokens.size(); ++i)
            if (!parseObjNumber(line.tokens[i].text))
                fail(line, line.tokens[i].column,
                     fmt::format("expected a finite number, found \"{}\"", line.tokens[i].text));
        return line.tokens.size() - 1;
    }

    const std::string& m_file;
    std::vector<MtlBlock> m_blocks;
};

Rgb colour(const tinyobj::real_t (&c)[3], bool grey) { return grey ? Rgb{c[0], c[0], c[0]} : Rgb{c[0], c[1], c[2]}; }

std::optional<ObjTexture> textureOf(const std::filesystem::path& mtlPath, std::string name,
                                    const tinyobj::texture_option_t& options) {
    if (name.empty()) return std::nullopt;
    for (char& c : name)
        if (c == '\\') c = '/';
    const std::filesystem::path file(name);
    ObjTexture texture;
    texture.file = file.is_absolute() ? file : (mtlPath.parent_path() / file).lexically_normal();
    texture.scale = {options.scale[0], options.scale[1]};
    texture.offset = {options.origin_offset[0], options.origin_offset[1]};
    texture.clamp = options.clamp;
    texture.bumpMultiplier = options.bump_multiplier;
    return texture;
}

}  // namespace

std::vector<ObjMaterial> readMtl(const std::filesystem::path& path, const std::string& file) {
    const std::string text = readObjText(path, file);
    const std::vector<MtlBlock> blocks = MtlScanner(file).run(text);

    std::map<std::string, int> materialMap;
    std::vector<tinyobj::material_t> parsed;
    std::string warnings, errors;
    std::istringstream stream(text);
    tinyobj::LoadMtl(&materialMap, &parsed, &stream, &warnings, &errors);
    if (!warnings.empty()) {
        std::istringstream lines(warnings);
        for (std::string line; std::getline(lines, line);)
            if (!line.empty()) warn(Diagnostic{Severity::Warning, file, 0, 0, "", line, ""});
    }

    // tinyobjloader keeps one material per named newmtl, in order, plus an unnamed default.
    std::vector<ObjMaterial> materials;
    std::size_t block = 0;
    for (const tinyobj::material_t& m : parsed) {
        if (m.name.empty()) continue;
        if (block == blocks.size())
            throw ObjError(Diagnostic{Severity::Error, file, 0, 0, "",
                                      "tinyobjloader found more materials than newmtl lines", ""});
        const MtlBlock& b = blocks[block++];
        ObjMaterial out;
        out.name = b.name;
        out.diffuse = colour(m.diffuse, b.grey[0]);
        out.specular = colour(m.specular, b.grey[1]);
        out.emission = colour(m.emission, b.grey[2]);
        out.shininess = m.shininess;
        out.ior = m.ior;
        out.dissolve = m.dissolve;
        out.illum = m.illum;
        if (b.roughness) out.roughness = m.roughness;
        if (b.metallic) out.metallic = m.metallic;
        if (b.clearcoat) out.clearcoat = m.clearcoat_thickness;
        if (b.clearcoatRoughness) out.clearcoatRoughness = m.clearcoat_roughness;
        if (b.sheen) out.sheen = m.sheen;
        if (b.anisotropy) out.anisotropy = m.anisotropy;
        out.diffuseMap = textureOf(path, m.diffuse_texname, m.diffuse_texopt);
        out.roughnessMap = textureOf(path, m.roughness_texname, m.roughness_texopt);
        out.metallicMap = textureOf(path, m.metallic_texname, m.metallic_texopt);
        out.emissionMap = textureOf(path, m.emissive_texname, m.emissive_texopt);
        out.normalMap = textureOf(path, m.normal_texname, m.normal_texopt);
        out.bumpMap = textureOf(path, m.bump_texname, m.bump_texopt);
        out.alphaMap = textureOf(path, m.alpha_texname, m.alpha_texopt);
        out.file = file;
        out.line = b.line;
        materials.push_back(std::move(out));
    }
    return materials;
}

}  // namespace versor
