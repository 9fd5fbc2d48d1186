#include "renderer/geometry/tangent_generation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include <fmt/format.h>

#include "renderer/core/error.h"

namespace versor {
namespace {

// v made orthogonal to unit n, or v itself when n is zero (a mesh without normals).
Vec3 orthogonalTo(const Vec3& v, const Vec3& n) { return v - n * dot(n, v); }

Vec3 unitOr(const Vec3& v, const Vec3& fallback) {
    const double l = length(v);
    return l > 0.0 && std::isfinite(l) ? v / l : fallback;
}

// Any unit vector orthogonal to unit n (x when n is zero).
Vec3 anyOrthogonal(const Vec3& n) {
    const Vec3 axis = std::abs(n.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    return unitOr(orthogonalTo(axis, n), Vec3{1, 0, 0});
}

// The angle at corner p0 between the edges to p1 and p2; 0 for a degenerate corner.
double cornerAngle(const Vec3& p0, const Vec3& p1, const Vec3& p2) {
    const Vec3 a = p1 - p0, b = p2 - p0;
    const double la = length(a), lb = length(b);
    if (!(la > 0.0 && lb > 0.0)) return 0.0;
    return std::acos(std::clamp(dot(a, b) / (la * lb), -1.0, 1.0));
}

}  // namespace

void generateTangents(TriangleMesh& mesh) {
    if (mesh.uvs.empty())
        throw Error(fmt::format("mesh \"{}\": has no texture coordinates, which tangents are made from", mesh.name));
    const std::size_t vertexCount = mesh.positions.size();
    const bool hasNormals = !mesh.normals.empty();
    const auto vertexNormal = [&](std::uint32_t v) {
        return hasNormals ? unitOr(Vec3(mesh.normals[v]), Vec3{}) : Vec3{};
    };
    // Per vertex, the tangent sums of its right-handed [0] and left-handed [1] triangles, and
    // whether a triangle of each handedness uses it.
    std::vector<std::array<Vec3, 2>> sums(vertexCount);
    std::vector<std::array<bool, 2>> used(vertexCount, {false, false});
    std::vector<bool> leftHanded(mesh.triangles.size(), false);

    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const Triangle& tri = mesh.triangles[t];
        const Vec3 p[3] = {Vec3(mesh.positions[tri[0]]), Vec3(mesh.positions[tri[1]]), Vec3(mesh.positions[tri[2]])};
        const Vec2f uv0 = mesh.uvs[tri[0]];
        const double du1 = double(mesh.uvs[tri[1]].x) - uv0.x, dv1 = double(mesh.uvs[tri[1]].y) - uv0.y;
        const double du2 = double(mesh.uvs[tri[2]].x) - uv0.x, dv2 = double(mesh.uvs[tri[2]].y) - uv0.y;
        const Vec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
        Vec3 face = cross(e1, e2);
        if (hasNormals && dot(face, Vec3(mesh.normals[tri[0]] + mesh.normals[tri[1]] + mesh.normals[tri[2]])) < 0.0)
            face = -face;
        const double det = du1 * dv2 - du2 * dv1;
        const Vec3 dpdu = (e1 * dv2 - e2 * dv1) / det, dpdv = (e2 * du1 - e1 * du2) / det;
        const bool degenerate =
            !(std::abs(det) > 0.0) || !isFinite(dpdu) || !isFinite(dpdv) || lengthSquared(face) == 0.0;
        const bool left = !degenerate && dot(cross(face, dpdu), dpdv) < 0.0;
        leftHanded[t] = left;
        const Vec3 unitFace = unitOr(face, Vec3{});
        for (int k = 0; k < 3; ++k) {
            used[tri[k]][left] = true;
            if (degenerate) continue;
            const Vec3 n = hasNormals ? vertexNormal(tri[k]) : unitFace;
            const Vec3 corner = unitOr(orthogonalTo(dpdu, n), Vec3{});
            sums[tri[k]][left] += corner * cornerAngle(p[k], p[(k + 1) % 3], p[(k + 2) % 3]);
        }
    }

    // A vertex that both handednesses use is split: its left-handed triangles get a copy.
    std::vector<std::uint32_t> leftCopy(vertexCount);
    for (std::size_t v = 0; v < vertexCount; ++v) {
        leftCopy[v] = static_cast<std::uint32_t>(v);
        if (!(used[v][0] && used[v][1])) continue;
        leftCopy[v] = static_cast<std::uint32_t>(mesh.positions.size());
        mesh.positions.push_back(mesh.positions[v]);
        if (hasNormals) mesh.normals.push_back(mesh.normals[v]);
        mesh.uvs.push_back(mesh.uvs[v]);
        if (!mesh.colors.empty()) mesh.colors.push_back(mesh.colors[v]);
    }
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        if (leftHanded[t])
            for (std::uint32_t& index : mesh.triangles[t]) index = leftCopy[index];

    mesh.tangents.assign(mesh.positions.size(), VertexTangent{});
    const auto setTangent = [&](std::uint32_t target, std::size_t source, int handedness) {
        const Vec3 n = vertexNormal(target);
        const Vec3 direction = unitOr(orthogonalTo(sums[source][handedness], n), anyOrthogonal(n));
        mesh.tangents[target] = {Vec3f(direction), handedness == 1 ? -1.0f : 1.0f};
    };
    for (std::size_t v = 0; v < vertexCount; ++v) {
        if (used[v][0] || !used[v][1]) setTangent(static_cast<std::uint32_t>(v), v, 0);
        if (used[v][1]) setTangent(leftCopy[v], v, 1);
    }
}

}  // namespace versor
