#include "renderer/geometry/shapes.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <tuple>

namespace versor {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// ---- Geodesic sphere ----------------------------------------------------------------------

// The icosahedron with vertices at both poles (so only those two need pole handling in uv) and
// two rings of five at latitude +-atan(1/2), the lower ring turned by 36 degrees.
struct Icosahedron {
    std::array<Vec3, 12> vertices;
    std::array<std::array<int, 3>, 20> faces;
};

Vec3 fromLongitudeLatitude(double longitude, double latitude) {
    // The inverse of u = atan2(-z, x) / 2pi, v = 1/2 + asin(y) / pi.
    return {std::cos(latitude) * std::cos(longitude), std::sin(latitude), -std::cos(latitude) * std::sin(longitude)};
}

Icosahedron makeIcosahedron() {
    Icosahedron ico;
    const double ringLatitude = std::atan(0.5);
    ico.vertices[0] = {0, 1, 0};
    ico.vertices[11] = {0, -1, 0};
    for (int k = 0; k < 5; ++k) {
        ico.vertices[1 + k] = fromLongitudeLatitude(kTwoPi * k / 5, ringLatitude);
        ico.vertices[6 + k] = fromLongitudeLatitude(kTwoPi * (k + 0.5) / 5, -ringLatitude);
    }
    int f = 0;
    for (int k = 0; k < 5; ++k) {
        const int u0 = 1 + k, u1 = 1 + (k + 1) % 5, l0 = 6 + k, l1 = 6 + (k + 1) % 5;
        ico.faces[f++] = {0, u0, u1};
        ico.faces[f++] = {u0, l0, u1};
        ico.faces[f++] = {u1, l0, l1};
        ico.faces[f++] = {11, l1, l0};
    }
    // Orient every face counter-clockwise seen from outside rather than trusting the listing.
    for (auto& face : ico.faces) {
        const Vec3 &a = ico.vertices[face[0]], &b = ico.vertices[face[1]], &c = ico.vertices[face[2]];
        if (dot(cross(b - a, c - a), a + b + c) < 0) std::swap(face[1], face[2]);
    }
    return ico;
}

// Welds grid points shared by neighbouring faces: a point on an icosahedron edge is computed
// once, from the edge's lower-numbered end, so both faces get the same index.
class GeodesicBuilder {
public:
    explicit GeodesicBuilder(int frequency) : m_n(frequency), m_ico(makeIcosahedron()) {
        for (const Vec3& v : m_ico.vertices) m_points.push_back(v);
    }

    std::vector<Vec3> points() const { return m_points; }
    const std::vector<Triangle>& triangles() const { return m_triangles; }

    void build() {
        for (const auto& face : m_ico.faces) subdivide(face);
    }

private:
    std::uint32_t add(const Vec3& p) {
        m_points.push_back(normalize(p));
        return static_cast<std::uint32_t>(m_points.size() - 1);
    }

    // Point s of m_n along the edge from icosahedron vertex a to b.
    std::uint32_t edgePoint(int a, int b, int s) {
        if (s == 0) return static_cast<std::uint32_t>(a);
        if (s == m_n) return static_cast<std::uint32_t>(b);
        if (a > b) return edgePoint(b, a, m_n - s);
        const auto key = std::make_tuple(a, b, s);
        if (auto it = m_edgePoints.find(key); it != m_edgePoints.end()) return it->second;
        const double t = double(s) / m_n;
        return m_edgePoints[key] = add(m_ico.vertices[a] * (1 - t) + m_ico.vertices[b] * t);
    }

    // Grid point i steps towards b and j towards c from a.
    std::uint32_t gridPoint(const std::array<int, 3>& f, int i, int j) {
        if (j == 0) return edgePoint(f[0], f[1], i);
        if (i == 0) return edgePoint(f[0], f[2], j);
        if (i + j == m_n) return edgePoint(f[1], f[2], j);
        const double wb = double(i) / m_n, wc = double(j) / m_n;
        const Vec3 &a = m_ico.vertices[f[0]], &b = m_ico.vertices[f[1]], &c = m_ico.vertices[f[2]];
        return add(a * (1 - wb - wc) + b * wb + c * wc);
    }

    void subdivide(const std::array<int, 3>& f) {
        // Interior points are made once per face, so index them for this face only.
        std::vector<std::vector<std::uint32_t>> grid(m_n + 1);
        for (int i = 0; i <= m_n; ++i)
            for (int j = 0; i + j <= m_n; ++j) grid[i].push_back(gridPoint(f, i, j));
        for (int i = 0; i < m_n; ++i)
            for (int j = 0; i + j < m_n; ++j) {
                m_triangles.push_back({grid[i][j], grid[i + 1][j], grid[i][j + 1]});
                if (i + j + 1 < m_n) m_triangles.push_back({grid[i + 1][j], grid[i + 1][j + 1], grid[i][j + 1]});
            }
    }

    int m_n;
    Icosahedron m_ico;
    std::vector<Vec3> m_points;
    std::vector<Triangle> m_triangles;
    std::map<std::tuple<int, int, int>, std::uint32_t> m_edgePoints;
};

Vec2 sphereUv(const Vec3& p) {
    double u = std::atan2(-p.z, p.x) / kTwoPi;
    if (u < 0) u += 1;
    return {u, 0.5 + std::asin(std::clamp(p.y, -1.0, 1.0)) / std::numbers::pi};
}

// Gives every triangle uvs it can interpolate linearly: a triangle straddling the seam (u spread
// over half the circle) takes copies of its low-u vertices at u + 1, and a triangle at a pole
// takes its own copy of the pole at the mean u of its other two vertices.
void assignSphereUvs(TriangleMesh& mesh) {
    const std::size_t original = mesh.positions.size();
    std::vector<Vec2> uv(original);
    for (std::size_t i = 0; i < original; ++i) uv[i] = sphereUv(Vec3(mesh.positions[i]));
    std::map<std::uint32_t, std::uint32_t> shifted;
    const auto copyVertex = [&](std::uint32_t from, const Vec2& newUv) {
        mesh.positions.push_back(mesh.positions[from]);
        mesh.normals.push_back(mesh.normals[from]);
        uv.push_back(newUv);
        return static_cast<std::uint32_t>(mesh.positions.size() - 1);
    };
    // The builder stores the icosahedron's vertices first: 0 is the +y pole, 11 the -y pole.
    const auto isPole = [](std::uint32_t i) { return i == 0 || i == 11; };
    for (Triangle& tri : mesh.triangles) {
        double lo = 1, hi = 0;
        for (std::uint32_t i : tri)
            if (!isPole(i)) lo = std::min(lo, uv[i].x), hi = std::max(hi, uv[i].x);
        if (hi - lo > 0.5)
            for (std::uint32_t& i : tri)
                if (!isPole(i) && uv[i].x < 0.5) {
                    auto it = shifted.find(i);
                    if (it == shifted.end()) it = shifted.emplace(i, copyVertex(i, {uv[i].x + 1, uv[i].y})).first;
                    i = it->second;
                }
        for (int k = 0; k < 3; ++k)
            if (isPole(tri[k])) {
                const double u = 0.5 * (uv[tri[(k + 1) % 3]].x + uv[tri[(k + 2) % 3]].x);
                tri[k] = copyVertex(tri[k], {u, uv[tri[k]].y});
            }
    }
    mesh.uvs.reserve(uv.size());
    for (const Vec2& t : uv) mesh.uvs.push_back({float(t.x), float(t.y)});
}

// ---- Planar faces -------------------------------------------------------------------------

// Appends the unit square centred at `centre` with outward normal n whose u axis is `right`;
// v runs along n x right, so (right, up, n) is right-handed and the face is not mirrored.
void addSquare(TriangleMesh& mesh, const Vec3f& centre, const Vec3f& n, const Vec3f& right) {
    const Vec3f up = cross(n, right);
    const auto first = static_cast<std::uint32_t>(mesh.positions.size());
    for (int k = 0; k < 4; ++k) {
        const float u = (k == 1 || k == 2) ? 1.0f : 0.0f, v = (k >= 2) ? 1.0f : 0.0f;
        mesh.positions.push_back(centre + right * (u - 0.5f) + up * (v - 0.5f));
        mesh.normals.push_back(n);
        mesh.uvs.push_back({u, v});
    }
    // Corners (0,0), (1,0), (1,1), (0,1): counter-clockwise about n.
    mesh.triangles.push_back({first, first + 1, first + 2});
    mesh.triangles.push_back({first, first + 2, first + 3});
}

}  // namespace

TriangleMesh makeSphere() {
    GeodesicBuilder builder(kSphereFrequency);
    builder.build();
    TriangleMesh mesh;
    mesh.name = "sphere";
    for (const Vec3& p : builder.points()) {
        mesh.positions.push_back(Vec3f(p));
        mesh.normals.push_back(Vec3f(p));
    }
    mesh.triangles = builder.triangles();
    assignSphereUvs(mesh);
    return mesh;
}

TriangleMesh makeBox() {
    TriangleMesh mesh;
    mesh.name = "box";
    const Vec3f x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
    // Side faces keep v = +y; top and bottom take u = +x.
    addSquare(mesh, x * 0.5f, x, -z);
    addSquare(mesh, -x * 0.5f, -x, z);
    addSquare(mesh, z * 0.5f, z, x);
    addSquare(mesh, -z * 0.5f, -z, -x);
    addSquare(mesh, y * 0.5f, y, x);
    addSquare(mesh, -y * 0.5f, -y, x);
    return mesh;
}

TriangleMesh makeRectangle() {
    TriangleMesh mesh;
    mesh.name = "rectangle";
    addSquare(mesh, {0, 0, 0}, {0, 1, 0}, {1, 0, 0});
    return mesh;
}

TriangleMesh makeDisk() {
    TriangleMesh mesh;
    mesh.name = "disk";
    const Vec3f up{0, 1, 0};
    mesh.positions.push_back({0, 0, 0});
    mesh.normals.push_back(up);
    mesh.uvs.push_back({0.5f, 0.5f});
    for (int k = 0; k < kDiskSegments; ++k) {
        // Angle measured from +x towards -z: counter-clockwise seen from +y.
        const double angle = kTwoPi * k / kDiskSegments;
        const float x = float(std::cos(angle)), z = float(-std::sin(angle));
        mesh.positions.push_back({x, 0, z});
        mesh.normals.push_back(up);
        mesh.uvs.push_back({(x + 1) / 2, (1 - z) / 2});
    }
    for (std::uint32_t k = 0; k < kDiskSegments; ++k) mesh.triangles.push_back({0, 1 + k, 1 + (k + 1) % kDiskSegments});
    return mesh;
}

}  // namespace versor
