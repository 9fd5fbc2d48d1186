#include "renderer/geometry/polygon_triangulation.h"

#include <cmath>

namespace versor {
namespace {

using Corner = std::array<std::uint32_t, 3>;

// The polygon seen along its normal: 2D coordinates and the sign that makes its winding positive.
struct Projection {
    int u = 0, v = 1;
    double sign = 1;

    // Twice the signed area of triangle abc, positive when counter-clockwise like the polygon.
    double cross(const Vec3& a, const Vec3& b, const Vec3& c) const {
        return sign * ((b[u] - a[u]) * (c[v] - a[v]) - (b[v] - a[v]) * (c[u] - a[u]));
    }
};

Projection projectionAlong(const Vec3& n) {
    // Drop the dominant axis k and keep the next two in cyclic order, so (u, v, k) is right-handed
    // and a polygon counter-clockwise about +k stays counter-clockwise in 2D.
    int k = 0;
    if (std::abs(n.y) > std::abs(n[k])) k = 1;
    if (std::abs(n.z) > std::abs(n[k])) k = 2;
    return {(k + 1) % 3, (k + 2) % 3, n[k] < 0 ? -1.0 : 1.0};
}

std::vector<Corner> triangulateQuad(std::span<const Vec3> p, const Projection& proj) {
    for (std::uint32_t r = 0; r < 4; ++r)
        if (proj.cross(p[(r + 3) % 4], p[r], p[(r + 1) % 4]) <= 0)
            // Reflex (or flat) at r: only the diagonal from r lies inside.
            return {{r, (r + 1) % 4, (r + 2) % 4}, {r, (r + 2) % 4, (r + 3) % 4}};
    if (lengthSquared(p[2] - p[0]) <= lengthSquared(p[3] - p[1])) return {{0, 1, 2}, {0, 2, 3}};
    return {{0, 1, 3}, {1, 2, 3}};
}

// True if no other corner still in the polygon lies in triangle (a, b, c) or on its edges.
bool isEmptyEar(std::span<const Vec3> p, const std::vector<std::uint32_t>& ring, std::size_t i,
                const Projection& proj) {
    const std::size_t m = ring.size();
    const Vec3 &a = p[ring[(i + m - 1) % m]], &b = p[ring[i]], &c = p[ring[(i + 1) % m]];
    for (std::size_t j = 0; j < m; ++j) {
        if (j == i || j == (i + 1) % m || j == (i + m - 1) % m) continue;
        const Vec3& q = p[ring[j]];
        if (q == a || q == b || q == c) continue;
        if (proj.cross(a, b, q) >= 0 && proj.cross(b, c, q) >= 0 && proj.cross(c, a, q) >= 0) return false;
    }
    return true;
}

std::vector<Corner> earClip(std::span<const Vec3> p, const Projection& proj) {
    std::vector<std::uint32_t> ring(p.size());
    for (std::uint32_t i = 0; i < ring.size(); ++i) ring[i] = i;
    std::vector<Corner> triangles;
    std::size_t start = 0;
    while (ring.size() > 3) {
        const std::size_t m = ring.size();
        bool clipped = false;
        for (std::size_t attempt = 0; attempt < m && !clipped; ++attempt) {
            const std::size_t i = (start + attempt) % m;
            const std::uint32_t prev = ring[(i + m - 1) % m], cur = ring[i], next = ring[(i + 1) % m];
            if (proj.cross(p[prev], p[cur], p[next]) <= 0 || !isEmptyEar(p, ring, i, proj)) continue;
            triangles.push_back({prev, cur, next});
            ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
            start = i % ring.size();
            clipped = true;
        }
        if (!clipped) {
            // No ear: the rest self-intersects or is degenerate. Fan it rather than drop it.
            for (std::size_t j = 1; j + 1 < ring.size(); ++j) triangles.push_back({ring[0], ring[j], ring[j + 1]});
            return triangles;
        }
    }
    triangles.push_back({ring[0], ring[1], ring[2]});
    return triangles;
}

}  // namespace

Vec3 polygonNormal(std::span<const Vec3> corners) {
    // The fan from corner 0 sums to Newell's normal and is exact for any translation.
    Vec3 n;
    for (std::size_t i = 1; i + 1 < corners.size(); ++i)
        n += cross(corners[i] - corners[0], corners[i + 1] - corners[0]);
    return n;
}

std::vector<std::array<std::uint32_t, 3>> triangulatePolygon(std::span<const Vec3> corners) {
    if (corners.size() == 3) return {{0, 1, 2}};
    const Vec3 n = polygonNormal(corners);
    if (lengthSquared(n) == 0) {
        std::vector<Corner> fan;
        for (std::uint32_t j = 1; j + 1 < corners.size(); ++j) fan.push_back({0, j, j + 1});
        return fan;
    }
    const Projection proj = projectionAlong(n);
    return corners.size() == 4 ? triangulateQuad(corners, proj) : earClip(corners, proj);
}

}  // namespace versor
