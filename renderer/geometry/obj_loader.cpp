#include "renderer/geometry/obj_loader.h"

#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <unordered_map>

#include <fmt/format.h>
#include <tiny_obj_loader.h>

#include "renderer/core/warnings.h"
#include "renderer/geometry/mtl_reader.h"
#include "renderer/geometry/obj_error.h"
#include "renderer/geometry/obj_scan.h"
#include "renderer/geometry/obj_text.h"
#include "renderer/geometry/polygon_triangulation.h"

namespace versor {
namespace {

// Reads no materials: readMtl reads every mtllib instead. tinyobjloader would stop at the first
// file of an mtllib line that opens, and forget the usemtl names it does not find.
class SkipMaterials final : public tinyobj::MaterialReader {
public:
    bool operator()(const std::string&, std::vector<tinyobj::material_t>*, std::map<std::string, int>*, std::string*,
                    std::string*) override {
        return true;
    }
};

// One mesh vertex: the index triple of a face corner. A corner without a normal in a mesh that
// has normals gets its face's normal, so its key names the face instead: vn = -2 - face.
struct CornerKey {
    int v, vt, vn;
    friend bool operator==(const CornerKey&, const CornerKey&) = default;
};

struct CornerKeyHash {
    std::size_t operator()(const CornerKey& k) const {
        std::size_t h = std::hash<int>()(k.v);
        h = h * 0x9E3779B97F4A7C15ull + std::hash<int>()(k.vt);
        return h * 0x9E3779B97F4A7C15ull + std::hash<int>()(k.vn);
    }
};

class MeshBuilder {
public:
    MeshBuilder(const tinyobj::attrib_t& attrib, const std::vector<tinyobj::shape_t>& shapes, const ObjScan& scan,
                const std::string& file)
        : m_attrib(attrib), m_scan(scan), m_file(file) {
        for (const tinyobj::shape_t& shape : shapes)
            for (const tinyobj::index_t& corner : shape.mesh.indices) {
                m_hasNormals |= corner.normal_index >= 0;
                m_hasUvs |= corner.texcoord_index >= 0;
            }
        m_mesh.name = file;
        m_mesh.materialSlotNames = scan.slotNames;
    }

    void addPolygon(std::span<const tinyobj::index_t> corners, std::size_t face) {
        std::vector<Vec3> p(corners.size());
        for (std::size_t i = 0; i < corners.size(); ++i) p[i] = position(corners[i].vertex_index);
        const Vec3 n = polygonNormal(p);
        const Vec3f flatNormal = lengthSquared(n) > 0 ? Vec3f(normalize(n)) : Vec3f{};
        for (const auto& tri : triangulatePolygon(p)) {
            Triangle out;
            for (int k = 0; k < 3; ++k) out[k] = vertex(corners[tri[k]], face, flatNormal);
            m_mesh.triangles.push_back(out);
            m_mesh.materialSlots.push_back(m_scan.faces[face].slot);
        }
    }

    TriangleMesh finish() {
        if (m_firstFaceWithoutUv)
            warn(Diagnostic{
                Severity::Warning, m_file, m_firstFaceWithoutUv, 0, "",
                "faces without texture coordinates in a mesh that has them get uv (0, 0); this is the first", ""});
        return std::move(m_mesh);
    }

private:
    Vec3 position(int v) const {
        const float* p = &m_attrib.vertices[3 * std::size_t(v)];
        return {p[0], p[1], p[2]};
    }

    std::uint32_t vertex(const tinyobj::index_t& corner, std::size_t face, const Vec3f& flatNormal) {
        CornerKey key{corner.vertex_index, m_hasUvs ? corner.texcoord_index : -1, -1};
        if (m_hasNormals) key.vn = corner.normal_index >= 0 ? corner.normal_index : -2 - int(face);
        const auto [it, added] = m_vertices.emplace(key, static_cast<std::uint32_t>(m_mesh.positions.size()));
        if (!added) return it->second;
        m_mesh.positions.push_back(Vec3f(position(key.v)));
        if (m_hasNormals) {
            const float* n = key.vn >= 0 ? &m_attrib.normals[3 * std::size_t(key.vn)] : nullptr;
            m_mesh.normals.push_back(n ? Vec3f{n[0], n[1], n[2]} : flatNormal);
        }
        if (m_hasUvs) {
            if (key.vt >= 0) {
                m_mesh.uvs.push_back(
                    {m_attrib.texcoords[2 * std::size_t(key.vt)], m_attrib.texcoords[2 * std::size_t(key.vt) + 1]});
            } else {
                m_mesh.uvs.push_back({0, 0});
                if (!m_firstFaceWithoutUv) m_firstFaceWithoutUv = m_scan.faces[face].line;
            }
        }
        return it->second;
    }

    const tinyobj::attrib_t& m_attrib;
    const ObjScan& m_scan;
    const std::string& m_file;
    bool m_hasNormals = false, m_hasUvs = false;
    int m_firstFaceWithoutUv = 0;
    TriangleMesh m_mesh;
    std::unordered_map<CornerKey, std::uint32_t, CornerKeyHash> m_vertices;
};

// tinyobjloader's errors end in "line N.)" where it knows the line.
Diagnostic tinyobjError(const std::string& file, const std::string& error) {
    Diagnostic d{Severity::Error, file, 0, 0, "", error, ""};
    while (!d.message.empty() && (d.message.back() == '\n' || d.message.back() == ' ')) d.message.pop_back();
    std::smatch match;
    if (std::regex_search(error, match, std::regex(R"(line (\d+))"))) d.line = std::stoi(match[1]);
    d.message = "tinyobjloader: " + d.message;
    return d;
}

std::vector<ObjMaterial> readLibraries(const std::filesystem::path& objPath, const std::string& file,
                                       const ObjScan& scan) {
    std::vector<ObjMaterial> materials;
    std::set<std::string> read;
    for (const ObjScan::Library& library : scan.libraries) {
        if (!read.insert(library.name).second) continue;
        std::string name = library.name;
        for (char& c : name)
            if (c == '\\') c = '/';  // written on Windows
        const std::filesystem::path path = objPath.parent_path() / name;
        std::vector<ObjMaterial> found;
        try {
            found = readMtl(path, path.string());
        } catch (const ObjError& e) {
            // A library that cannot be opened is the OBJ's error, at its mtllib line.
            if (e.diagnostic().line > 0) throw;
            throw ObjError(Diagnostic{Severity::Error, file, library.place.line, library.place.column, "",
                                      fmt::format("material library \"{}\": {}", path.string(), e.diagnostic().message),
                                      library.place.sourceLine});
        }
        for (ObjMaterial& m : found) materials.push_back(std::move(m));
    }
    std::vector<ObjMaterial> unique;
    std::map<std::string, std::size_t> byName;
    for (ObjMaterial& m : materials) {
        if (const auto it = byName.find(m.name); it != byName.end()) {
            const ObjMaterial& first = unique[it->second];
            warn(Diagnostic{Severity::Warning, m.file, m.line, 0, "",
                            fmt::format("material \"{}\" is defined again; the first definition ({}:{}) is used",
                                        m.name, first.file, first.line),
                            ""});
            continue;
        }
        byName.emplace(m.name, unique.size());
        unique.push_back(std::move(m));
    }
    return unique;
}

void warnUndefinedMaterials(const std::string& file, const ObjScan& scan, const std::vector<ObjMaterial>& materials) {
    if (scan.libraries.empty()) return;
    std::set<std::string> defined;
    for (const ObjMaterial& m : materials) defined.insert(m.name);
    for (std::size_t i = 0; i < scan.slotNames.size(); ++i) {
        if (scan.slotNames[i].empty() || defined.count(scan.slotNames[i])) continue;
        const ObjScan::Place& place = scan.slotPlaces[i];
        warn(Diagnostic{
            Severity::Warning, file, place.line, place.column, "",
            fmt::format("material \"{}\" is not defined by any mtllib; the slot keeps its name", scan.slotNames[i]),
            place.sourceLine});
    }
}

}  // namespace

ObjFile loadObj(const std::filesystem::path& path) {
    const std::string file = path.string();
    std::string text = readObjText(path, file);
    const ObjScan scan = scanObj(text, file);
    if (scan.faces.empty())
        throw ObjError(
            Diagnostic{Severity::Error, file, 0, 0, "", "the file has no faces (points and lines are not loaded)", ""});

    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> ignored;
    std::string warnings, errors;
    std::istringstream stream(scan.cleanedText.empty() ? std::move(text) : scan.cleanedText);
    SkipMaterials skip;
    // Not triangulating keeps one entry per "f" line, so face k is the scan's face k.
    if (!tinyobj::LoadObj(&attrib, &shapes, &ignored, &warnings, &errors, &stream, &skip, false, false) ||
        !errors.empty())
        throw ObjError(tinyobjError(file, errors));
    // tinyobjloader's warnings here are about what the scan already rejected, or about usemtl
    // names it could not resolve because it was given no materials.

    std::size_t faces = 0;
    for (const tinyobj::shape_t& shape : shapes) faces += shape.mesh.num_face_vertices.size();
    if (faces != scan.faces.size())
        throw ObjError(
            Diagnostic{Severity::Error, file, 0, 0, "",
                       fmt::format("tinyobjloader read {} faces where the file has {}", faces, scan.faces.size()), ""});

    MeshBuilder builder(attrib, shapes, scan, file);
    std::size_t face = 0;
    for (const tinyobj::shape_t& shape : shapes) {
        std::size_t offset = 0;
        for (unsigned char corners : shape.mesh.num_face_vertices) {
            builder.addPolygon(std::span(shape.mesh.indices).subspan(offset, corners), face++);
            offset += corners;
        }
    }

    ObjFile result;
    result.mesh = builder.finish();
    result.materials = readLibraries(path, file, scan);
    warnUndefinedMaterials(file, scan, result.materials);
    validate(result.mesh);
    return result;
}

}  // namespace versor
