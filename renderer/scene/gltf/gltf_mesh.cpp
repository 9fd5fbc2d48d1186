#include "renderer/scene/gltf/gltf_mesh.h"

#include <cmath>

#include <fmt/format.h>

#include "renderer/scene/gltf/gltf_accessor.h"

namespace versor {
namespace {

constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;
constexpr int kUnsignedByte = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
constexpr int kUnsignedShort = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
constexpr int kUnsignedInt = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;

struct PrimitiveReading {
    const GltfFile& file;
    const tinygltf::Primitive& primitive;
    std::string pointer;

    std::optional<AccessorValues> attribute(const std::string& name, const AccessorUse& use,
                                            std::optional<std::size_t> count) const {
        const auto found = primitive.attributes.find(name);
        if (found == primitive.attributes.end()) return std::nullopt;
        const std::string where = fmt::format("{}/attributes/{}", pointer, name);
        AccessorValues values = readAccessor(file, found->second, where, use);
        if (count && values.count() != *count)
            throw file.error(where, fmt::format("{} has {} elements, but POSITION has {}: every attribute of a "
                                                "primitive needs one element per vertex",
                                                name, values.count(), *count));
        for (const double value : values.values)
            if (!std::isfinite(value))
                throw file.error(where, fmt::format("{} holds {}: expected finite numbers", name, value));
        return values;
    }
};

Vec3f vec3At(const AccessorValues& values, std::size_t i) {
    return {float(values.at(i, 0)), float(values.at(i, 1)), float(values.at(i, 2))};
}

// COLOR_0 into mesh.colors: linear RGB (glTF's vertex colours are linear), VEC3 or VEC4 of
// floats or normalized unsigned bytes or shorts. Its alpha is not applied (coverage comes from
// the material alone), which a warning says when it matters: some alpha below 1 on a primitive
// whose material is not opaque.
void readVertexColors(const PrimitiveReading& reading, std::size_t vertexCount, TriangleMesh& mesh) {
    const auto found = reading.primitive.attributes.find("COLOR_0");
    if (found == reading.primitive.attributes.end()) return;
    const std::string where = reading.pointer + "/attributes/COLOR_0";
    const auto& accessors = reading.file.model().accessors;
    int type = TINYGLTF_TYPE_VEC3;
    if (found->second >= 0 && std::size_t(found->second) < accessors.size()) {
        type = accessors[std::size_t(found->second)].type;
        if (type != TINYGLTF_TYPE_VEC3 && type != TINYGLTF_TYPE_VEC4)
            throw reading.file.error(where,
                                     fmt::format("expected a VEC3 or VEC4 accessor of colours, found accessor {} "
                                                 "of {} component(s) per element",
                                                 found->second, tinygltf::GetNumComponentsInType(std::uint32_t(type))));
    }
    const std::optional<AccessorValues> colors =
        reading.attribute("COLOR_0", {"COLOR_0", type, {kFloat, kUnsignedByte, kUnsignedShort}}, vertexCount);
    bool translucent = false;
    mesh.colors.reserve(vertexCount);
    for (std::size_t i = 0; i < vertexCount; ++i) {
        const Vec3f color = vec3At(*colors, i);
        if (color.x < 0 || color.y < 0 || color.z < 0)
            throw reading.file.error(where, fmt::format("colour {} is ({}, {}, {}): expected components of at least 0",
                                                        i, color.x, color.y, color.z));
        mesh.colors.push_back(color);
        translucent = translucent || (type == TINYGLTF_TYPE_VEC4 && colors->at(i, 3) < 1.0);
    }
    const int material = reading.primitive.material;
    if (translucent && material >= 0 && std::size_t(material) < reading.file.model().materials.size() &&
        reading.file.model().materials[std::size_t(material)].alphaMode != "OPAQUE")
        reading.file.warn(where, "the alpha of vertex colours is not supported; the material's alpha is used alone");
}

// The vertex indices of the primitive's triangles in order (0, 1, 2, ... when it has none).
std::vector<std::uint32_t> vertexOrder(const PrimitiveReading& reading, std::size_t vertexCount) {
    std::vector<std::uint32_t> order;
    if (reading.primitive.indices < 0) {
        order.resize(vertexCount);
        for (std::size_t i = 0; i < vertexCount; ++i) order[i] = std::uint32_t(i);
        return order;
    }
    const std::string where = reading.pointer + "/indices";
    const AccessorValues indices =
        readAccessor(reading.file, reading.primitive.indices, where,
                     {"indices", TINYGLTF_TYPE_SCALAR, {kUnsignedByte, kUnsignedShort, kUnsignedInt}, false});
    order.reserve(indices.values.size());
    for (std::size_t i = 0; i < indices.values.size(); ++i) {
        const double index = indices.values[i];
        if (index >= double(vertexCount))
            throw reading.file.error(where, fmt::format("index {} is {}, past the primitive's {} vertices", i,
                                                        std::uint64_t(index), vertexCount));
        order.push_back(std::uint32_t(index));
    }
    return order;
}

// The specification's triangles for each mode (section 3.7.2.1): a strip's triangle i is
// (v_i, v_{i+1+i%2}, v_{i+2-i%2}), a fan's is (v_{i+1}, v_{i+2}, v_0), so every one winds the
// same way as the first.
std::vector<Triangle> trianglesOf(const PrimitiveReading& reading, const std::vector<std::uint32_t>& order) {
    std::vector<Triangle> triangles;
    const std::size_t n = order.size();
    switch (reading.primitive.mode) {
        case TINYGLTF_MODE_TRIANGLES:
            if (n % 3 != 0)
                reading.file.warn(reading.pointer, fmt::format("{} vertex indices are not whole triangles; the last {} "
                                                               "are left out",
                                                               n, n % 3));
            for (std::size_t i = 0; i + 2 < n; i += 3) triangles.push_back({order[i], order[i + 1], order[i + 2]});
            break;
        case TINYGLTF_MODE_TRIANGLE_STRIP:
            for (std::size_t i = 0; i + 2 < n; ++i)
                triangles.push_back({order[i], order[i + 1 + i % 2], order[i + 2 - i % 2]});
            break;
        default:  // TINYGLTF_MODE_TRIANGLE_FAN
            for (std::size_t i = 0; i + 2 < n; ++i) triangles.push_back({order[i + 1], order[i + 2], order[0]});
            break;
    }
    return triangles;
}

}  // namespace

std::optional<TriangleMesh> readPrimitive(const GltfFile& file, std::size_t meshIndex, std::size_t primitiveIndex,
                                          int uvSet) {
    const tinygltf::Mesh& gltfMesh = file.model().meshes[meshIndex];
    const PrimitiveReading reading{file, gltfMesh.primitives[primitiveIndex],
                                   fmt::format("/meshes/{}/primitives/{}", meshIndex, primitiveIndex)};
    const int mode = reading.primitive.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) {
        if (mode < 0 || mode > TINYGLTF_MODE_TRIANGLE_FAN)
            throw file.error(reading.pointer + "/mode", fmt::format("expected a mode from 0 to 6, found {}", mode));
        file.warn(reading.pointer + "/mode", "points and lines have no surface; this primitive is not rendered");
        return std::nullopt;
    }
    if (!reading.primitive.targets.empty())
        file.warn(reading.pointer + "/targets", "morph targets are not supported; the base mesh is rendered");

    const std::optional<AccessorValues> positions =
        reading.attribute("POSITION", {"POSITION", TINYGLTF_TYPE_VEC3, {kFloat}}, std::nullopt);
    if (!positions) throw file.error(reading.pointer + "/attributes", "expected a POSITION attribute");
    const std::size_t vertexCount = positions->count();

    TriangleMesh mesh;
    mesh.name = fmt::format("{}: mesh {}{} primitive {}", file.path(), meshIndex,
                            gltfMesh.name.empty() ? "" : fmt::format(" \"{}\"", gltfMesh.name), primitiveIndex);
    mesh.positions.reserve(vertexCount);
    for (std::size_t i = 0; i < vertexCount; ++i) mesh.positions.push_back(vec3At(*positions, i));
    if (const auto normals = reading.attribute("NORMAL", {"NORMAL", TINYGLTF_TYPE_VEC3, {kFloat}}, vertexCount))
        for (std::size_t i = 0; i < vertexCount; ++i) mesh.normals.push_back(vec3At(*normals, i));
    const std::string uvName = fmt::format("TEXCOORD_{}", uvSet);
    if (const auto uvs = reading.attribute(
            uvName, {"texture coordinates", TINYGLTF_TYPE_VEC2, {kFloat, kUnsignedByte, kUnsignedShort}}, vertexCount))
        // glTF's v runs down the image from its top edge, Versor's up from the bottom (texture.h).
        for (std::size_t i = 0; i < vertexCount; ++i)
            mesh.uvs.push_back({float(uvs->at(i, 0)), float(1.0 - uvs->at(i, 1))});
    if (const auto tangents = reading.attribute("TANGENT", {"TANGENT", TINYGLTF_TYPE_VEC4, {kFloat}}, vertexCount);
        tangents && !mesh.normals.empty() && !mesh.uvs.empty()) {
        // glTF's bitangent is cross(normal, tangent) * w with v down the image; with Versor's
        // v up, the handedness flips.
        for (std::size_t i = 0; i < vertexCount; ++i)
            mesh.tangents.push_back({vec3At(*tangents, i), tangents->at(i, 3) < 0 ? 1.0f : -1.0f});
    }
    readVertexColors(reading, vertexCount, mesh);

    mesh.triangles = trianglesOf(reading, vertexOrder(reading, vertexCount));
    if (mesh.triangles.empty()) {
        file.warn(reading.pointer, "the primitive has no triangle; it is not rendered");
        return std::nullopt;
    }
    try {
        validate(mesh);
    } catch (const Error& e) {
        throw file.error(reading.pointer, e.what());
    }
    return mesh;
}

}  // namespace versor
