// The triangle mesh as plain data: what the shape generators and the OBJ loader produce and what
// InstancedScene turns into an Embree prototype. One index stream for every vertex attribute
// (Embree's layout), so a vertex is a (position, normal, uv) triple.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "renderer/geometry/bounds3f.h"
#include "renderer/math/rgb.h"
#include "renderer/math/vec2.h"
#include "renderer/math/vec3.h"

namespace versor {

/// Three indices into the vertex arrays. Counter-clockwise seen from the front, so that the
/// geometric normal (p1 - p0) x (p2 - p0) points out of the front face.
using Triangle = std::array<std::uint32_t, 3>;

/// A vertex's tangent for normal maps, in MikkTSpace's convention: `direction` the unit
/// direction of increasing u, orthogonal to the vertex normal, and `sign` (+1 or -1) the
/// handedness, so that the bitangent (increasing v) is sign * cross(normal, direction).
struct VertexTangent {
    Vec3f direction;
    float sign = 1.0f;
};

/// An indexed triangle mesh in its object space.
struct TriangleMesh {
    /// Names the mesh in error messages: the file it came from or the shape it was built as.
    std::string name;
    /// One position per vertex.
    std::vector<Vec3f> positions;
    /// Empty (shade with the geometric normal) or one per vertex; need not be unit length.
    std::vector<Vec3f> normals;
    /// Empty (uv = (0, 0) everywhere) or one per vertex.
    std::vector<Vec2f> uvs;
    /// Empty or one per vertex: only a mesh that a normal map is read on has them
    /// (generateTangents, tangent_generation.h).
    std::vector<VertexTangent> tangents;
    /// Empty or one linear colour per vertex (a glTF's COLOR_0): multiplies the base colour (or
    /// albedo) of the mesh's materials where they are shaded.
    std::vector<Rgb> colors;
    /// The triangles, indexing all vertex arrays at once.
    std::vector<Triangle> triangles;
    /// Empty (every triangle uses slot 0) or one material slot per triangle.
    std::vector<std::uint32_t> materialSlots;
    /// The name of each slot (an OBJ's usemtl names); may be empty when there is one unnamed slot.
    std::vector<std::string> materialSlotNames;

    /// The material slot of triangle i.
    std::uint32_t materialSlot(std::size_t i) const { return materialSlots.empty() ? 0 : materialSlots[i]; }
};

/// Throws versor::Error naming the mesh and the first offending element unless: there is at
/// least one triangle; every index is in range; positions, normals, uvs, tangents and colours
/// are finite (a tangent's sign +1 or -1, a colour's components not negative); the attribute
/// arrays are empty or one per vertex; material slots are one per triangle (or none) and each
/// names an existing slot; and coordinates stay below 1e18 in magnitude (Embree silently drops
/// primitives beyond 1.844e18).
void validate(const TriangleMesh& mesh);

/// The bounds of the vertices that triangles use.
Bounds3f bounds(const TriangleMesh& mesh);

/// Area of triangle i, computed in double precision.
double triangleArea(const TriangleMesh& mesh, std::size_t i);

/// Sum of the triangle areas.
double surfaceArea(const TriangleMesh& mesh);

}  // namespace versor
