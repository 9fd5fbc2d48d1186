// Built-in shapes, generated as triangle meshes with normals and uvs. All are centred at the
// origin, y up; scene transforms place and size them. Every triangle is counter-clockwise seen
// from outside (its geometric normal points out), and vertex normals point out too.
#pragma once

#include "renderer/geometry/triangle_mesh.h"

namespace versor {

/// Icosahedron edges are cut into this many segments on the sphere.
inline constexpr int kSphereFrequency = 20;

/// Segments of the disk's rim.
inline constexpr int kDiskSegments = 96;

/// The unit sphere (radius 1, centre 0): a geodesic sphere, an icosahedron with each face cut
/// into kSphereFrequency^2 triangles projected onto the sphere, for triangles of even size
/// (largest/smallest area 1.9, where a UV sphere has slivers at the poles). 8000 triangles;
/// every facet lies within 7.3e-4 of the sphere (silhouette error < 1e-3 of the radius;
/// frequency 18 would give 9.0e-4, too close), and the vertices lie on it. Normals are the
/// normalized positions. uv is longitude/latitude: u = atan2(-z, x) / 2pi in [0, 1) (growing
/// counter-clockwise seen from +y, seam on the +x half of the xy plane), v = 1/2 + asin(y) / pi
/// (0 at the -y pole, 1 at +y); vertices on the seam and at the poles are duplicated so every
/// triangle interpolates uv without wrapping. Closed.
TriangleMesh makeSphere();

/// The unit cube [-1/2, 1/2]^3 (side 1): 6 faces x 2 triangles, 24 vertices, flat normals per
/// face, uvs (0,0)-(1,1) per face, upright and not mirrored seen from outside (v along +y on the
/// side faces, along -z on top, +z on the bottom). Closed.
TriangleMesh makeBox();

/// The square [-1/2, 1/2] x {0} x [-1/2, 1/2] (side 1) in the xz plane, facing +y: 2 triangles;
/// u = x + 1/2, v = 1/2 - z (not mirrored seen from above).
TriangleMesh makeRectangle();

/// The unit disk (radius 1) in the xz plane facing +y: a fan of kDiskSegments triangles round the
/// centre, rim vertices on the circle, so the rim lies within 1 - cos(pi / 96) = 5.4e-4 of it.
/// Planar uv like the rectangle's: u = (x + 1) / 2, v = (1 - z) / 2.
TriangleMesh makeDisk();

}  // namespace versor
