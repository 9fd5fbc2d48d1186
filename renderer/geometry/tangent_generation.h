// Per-vertex tangents for normal maps, generated at load for a mesh that has none, in the
// convention of MikkTSpace (Mikkelsen 2008, the tangent space Blender, Substance and glTF bake
// normal maps in):
//  - each triangle's tangent is dp/du from its positions and uvs, and its handedness the sign of
//    dot(cross(n, dp/du), dp/dv), n its face normal turned to its vertex normals' side;
//  - at each corner that tangent is made orthogonal to the vertex normal (Gram-Schmidt),
//    normalized and weighted by the corner's angle, and summed per vertex and handedness;
//  - a vertex shared by triangles of both handednesses (a mirrored-uv seam) is split in two, one
//    per handedness, so that neither side's tangents cancel the other's;
//  - each sum is made orthogonal to the vertex normal again and normalized.
// How it differs from the full MikkTSpace: it does not split vertices where the tangents of the
// triangles around them turn by more than an angle (MikkTSpace keeps such groups apart), it does
// not weld vertices that share position, normal and uv but not an index (the mesh's indexing is
// kept), and a triangle whose uvs are degenerate (zero uv area) adds nothing instead of taking
// its neighbours' tangent. Maps baked by MikkTSpace match it on smooth, sensibly unwrapped
// meshes; at hard uv discontinuities within one index they can differ.
#pragma once

#include "renderer/geometry/triangle_mesh.h"

namespace versor {

/// Sets mesh.tangents, one per vertex, splitting vertices as above (the new ones are appended,
/// copies of their originals' position, normal, uv and colour, and the triangles of the negative
/// handedness index them). A vertex whose sum is zero (its triangles' uvs are all degenerate)
/// takes any unit direction orthogonal to its normal. Throws versor::Error naming the mesh if it
/// has no uvs.
void generateTangents(TriangleMesh& mesh);

}  // namespace versor
