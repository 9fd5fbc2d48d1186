// The dense mesh of the render benchmark's second scene, generated at run time (a 1M-triangle
// OBJ would be 60 MB in the repository): a (2, 3) torus knot whose tube carries fine ripples, so
// that rays meet many small triangles at every angle and the BVH, not shading, dominates.
#pragma once

#include "renderer/geometry/triangle_mesh.h"

namespace versor::bench {

/// A rippled (2, 3) torus knot tube: `segments` rings along the knot, `sides` vertices per ring,
/// 2 * segments * sides triangles, with area-weighted vertex normals and no uvs. The knot lies in
/// the object's xy plane within radius 1 (|z| <= 0.42), centred on the origin. Requires
/// segments >= 3 and sides >= 3.
TriangleMesh makeTorusKnotMesh(int segments, int sides);

}  // namespace versor::bench
