// A glTF mesh primitive as a TriangleMesh: its indices (or none), triangle strips and fans
// unrolled into triangles with the specification's winding, and its POSITION, NORMAL, TANGENT,
// COLOR_0 and one TEXCOORD_n attribute.
#pragma once

#include <optional>

#include "renderer/geometry/triangle_mesh.h"
#include "renderer/scene/gltf/gltf_file.h"

namespace versor {

/// Primitive `primitive` of mesh `mesh` (both in range), with texture coordinates from
/// TEXCOORD_<uvSet> when it has them. Nothing, after a warning, for a primitive of points or
/// lines, which have no surface to render. Throws SceneError naming the JSON pointer of what is
/// wrong: an index past the vertices, an attribute of another count or type, a position that is
/// not finite.
std::optional<TriangleMesh> readPrimitive(const GltfFile& file, std::size_t mesh, std::size_t primitive, int uvSet);

}  // namespace versor
