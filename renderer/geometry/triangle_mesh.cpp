#include "renderer/geometry/triangle_mesh.h"

#include <cmath>

#include <fmt/format.h>

#include "renderer/core/error.h"

namespace versor {
namespace {

// Embree ignores primitives with coordinates beyond 1.844e18f; refuse them instead of dropping them.
constexpr float kMaxCoordinate = 1e18f;

bool isUsable(const Vec3f& p) {
    return isFinite(p) && std::abs(p.x) <= kMaxCoordinate && std::abs(p.y) <= kMaxCoordinate &&
           std::abs(p.z) <= kMaxCoordinate;
}

[[noreturn]] void fail(const TriangleMesh& mesh, const std::string& what) {
    throw Error(fmt::format("mesh \"{}\": {}", mesh.name, what));
}

void validateAttributes(const TriangleMesh& mesh) {
    const std::size_t n = mesh.positions.size();
    for (std::size_t i = 0; i < n; ++i)
        if (!isUsable(mesh.positions[i]))
            fail(mesh, fmt::format("position {} is ({}, {}, {}); expected finite coordinates below 1e18", i,
                                   mesh.positions[i].x, mesh.positions[i].y, mesh.positions[i].z));
    if (!mesh.normals.empty() && mesh.normals.size() != n)
        fail(mesh, fmt::format("{} normals for {} vertices; expected none or one per vertex", mesh.normals.size(), n));
    for (std::size_t i = 0; i < mesh.normals.size(); ++i)
        if (!isFinite(mesh.normals[i])) fail(mesh, fmt::format("normal {} is not finite", i));
    if (!mesh.uvs.empty() && mesh.uvs.size() != n)
        fail(mesh, fmt::format("{} uvs for {} vertices; expected none or one per vertex", mesh.uvs.size(), n));
    for (std::size_t i = 0; i < mesh.uvs.size(); ++i)
        if (!std::isfinite(mesh.uvs[i].x) || !std::isfinite(mesh.uvs[i].y))
            fail(mesh, fmt::format("uv {} is not finite", i));
    if (!mesh.tangents.empty() && mesh.tangents.size() != n)
        fail(mesh,
             fmt::format("{} tangents for {} vertices; expected none or one per vertex", mesh.tangents.size(), n));
    for (std::size_t i = 0; i < mesh.tangents.size(); ++i)
        if (!isFinite(mesh.tangents[i].direction) || (mesh.tangents[i].sign != 1.0f && mesh.tangents[i].sign != -1.0f))
            fail(mesh, fmt::format("tangent {} is not finite or its sign is not +1 or -1", i));
    if (!mesh.colors.empty() && mesh.colors.size() != n)
        fail(mesh, fmt::format("{} colours for {} vertices; expected none or one per vertex", mesh.colors.size(), n));
    for (std::size_t i = 0; i < mesh.colors.size(); ++i)
        if (!isFinite(mesh.colors[i]) || mesh.colors[i].x < 0 || mesh.colors[i].y < 0 || mesh.colors[i].z < 0)
            fail(mesh, fmt::format("colour {} is ({}, {}, {}); expected finite numbers of at least 0", i,
                                   mesh.colors[i].x, mesh.colors[i].y, mesh.colors[i].z));
}

void validateTriangles(const TriangleMesh& mesh) {
    if (mesh.triangles.empty()) fail(mesh, "has no triangles");
    const std::size_t n = mesh.positions.size();
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        for (std::uint32_t index : mesh.triangles[t])
            if (index >= n)
                fail(mesh, fmt::format("triangle {} uses vertex {}, but there are only {} vertices", t, index, n));
    if (!mesh.materialSlots.empty() && mesh.materialSlots.size() != mesh.triangles.size())
        fail(mesh, fmt::format("{} material slots for {} triangles; expected none or one per triangle",
                               mesh.materialSlots.size(), mesh.triangles.size()));
    const std::size_t slotCount = std::max<std::size_t>(1, mesh.materialSlotNames.size());
    for (std::size_t t = 0; t < mesh.materialSlots.size(); ++t)
        if (mesh.materialSlots[t] >= slotCount)
            fail(mesh, fmt::format("triangle {} uses material slot {}, but the mesh has {} slot(s)", t,
                                   mesh.materialSlots[t], slotCount));
}

}  // namespace

void validate(const TriangleMesh& mesh) {
    validateAttributes(mesh);
    validateTriangles(mesh);
}

Bounds3f bounds(const TriangleMesh& mesh) {
    Bounds3f b;
    for (const Triangle& tri : mesh.triangles)
        for (std::uint32_t index : tri) b.expand(mesh.positions[index]);
    return b;
}

double triangleArea(const TriangleMesh& mesh, std::size_t i) {
    const Triangle& tri = mesh.triangles[i];
    const Vec3 p0(mesh.positions[tri[0]]), p1(mesh.positions[tri[1]]), p2(mesh.positions[tri[2]]);
    return 0.5 * length(cross(p1 - p0, p2 - p0));
}

double surfaceArea(const TriangleMesh& mesh) {
    double sum = 0;
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) sum += triangleArea(mesh, i);
    return sum;
}

}  // namespace versor
