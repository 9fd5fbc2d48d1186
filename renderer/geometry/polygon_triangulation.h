// Splitting an OBJ polygon into triangles. Triangles keep the polygon's winding, so a polygon
// counter-clockwise seen from the front gives triangles whose normals point out of the front.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "renderer/math/vec3.h"

namespace versor {

/// Newell's normal of a polygon: twice its vector area, pointing out of the side from which the
/// corners run counter-clockwise; zero for a degenerate polygon. Robust for non-planar ones.
Vec3 polygonNormal(std::span<const Vec3> corners);

/// n - 2 triangles of corner indices covering the polygon (n >= 3 corners, in order).
/// Quads take their shorter diagonal when convex (the better split of a bent quad), the diagonal
/// from the reflex corner when not. Larger polygons are ear-clipped in the plane of their Newell
/// normal, so concave ones work; a self-intersecting or degenerate rest is fanned.
std::vector<std::array<std::uint32_t, 3>> triangulatePolygon(std::span<const Vec3> corners);

}  // namespace versor
