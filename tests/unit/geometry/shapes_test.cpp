#include "renderer/geometry/shapes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <tuple>

namespace versor {
namespace {

constexpr double kPi = std::numbers::pi;
// The silhouette error the shapes promise (of the radius).
constexpr double kMaxSilhouetteError = 1e-3;

Vec3 position(const TriangleMesh& mesh, std::uint32_t i) { return Vec3(mesh.positions[i]); }

Vec3 geometricNormal(const TriangleMesh& mesh, const Triangle& tri) {
    const Vec3 p0 = position(mesh, tri[0]), p1 = position(mesh, tri[1]), p2 = position(mesh, tri[2]);
    return normalize(cross(p1 - p0, p2 - p0));
}

Vec3 centroid(const TriangleMesh& mesh, const Triangle& tri) {
    return (position(mesh, tri[0]) + position(mesh, tri[1]) + position(mesh, tri[2])) / 3.0;
}

// Closed and consistently wound: after welding equal positions, every directed edge appears
// exactly once and its reverse exactly once.
void expectClosed(const TriangleMesh& mesh) {
    std::map<std::tuple<float, float, float>, int> weld;
    std::vector<int> welded;
    for (const Vec3f& p : mesh.positions)
        welded.push_back(weld.emplace(std::make_tuple(p.x, p.y, p.z), int(weld.size())).first->second);
    std::map<std::pair<int, int>, int> directed;
    for (const Triangle& tri : mesh.triangles)
        for (int k = 0; k < 3; ++k) ++directed[{welded[tri[k]], welded[tri[(k + 1) % 3]]}];
    int bad = 0;
    for (const auto& [edge, count] : directed) {
        const auto reverse = directed.find({edge.second, edge.first});
        if (count != 1 || reverse == directed.end() || reverse->second != 1) ++bad;
    }
    EXPECT_EQ(bad, 0) << mesh.name << ": edges not shared by exactly two oppositely wound triangles";
}

// Winding counter-clockwise in uv too, so textures are not mirrored seen from the front.
void expectUvsNotMirrored(const TriangleMesh& mesh) {
    int mirrored = 0;
    for (const Triangle& tri : mesh.triangles) {
        const Vec2f a = mesh.uvs[tri[0]], b = mesh.uvs[tri[1]], c = mesh.uvs[tri[2]];
        if ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x) <= 0) ++mirrored;
    }
    EXPECT_EQ(mirrored, 0) << mesh.name;
}

// Outward from the origin: every geometric normal and every vertex normal of its triangle.
void expectOutwardNormals(const TriangleMesh& mesh) {
    int inward = 0;
    for (const Triangle& tri : mesh.triangles) {
        const Vec3 ng = geometricNormal(mesh, tri);
        if (dot(ng, centroid(mesh, tri)) <= 0) ++inward;
        for (std::uint32_t i : tri)
            if (dot(Vec3(mesh.normals[i]), ng) <= 0) ++inward;
    }
    EXPECT_EQ(inward, 0) << mesh.name;
}

TEST(Shapes, AllAreValidWithNormalsAndUvs) {
    for (const TriangleMesh& mesh : {makeSphere(), makeBox(), makeRectangle(), makeDisk()}) {
        EXPECT_NO_THROW(validate(mesh)) << mesh.name;
        EXPECT_EQ(mesh.normals.size(), mesh.positions.size()) << mesh.name;
        EXPECT_EQ(mesh.uvs.size(), mesh.positions.size()) << mesh.name;
        expectUvsNotMirrored(mesh);
    }
}

TEST(Shapes, SphereLiesWithinItsSilhouetteErrorOfTheUnitSphere) {
    const TriangleMesh mesh = makeSphere();
    for (const Vec3f& p : mesh.positions) EXPECT_NEAR(length(Vec3(p)), 1.0, 1e-7);
    // A facet's plane distance bounds how far inside the sphere any point of it lies.
    double worst = 0;
    for (const Triangle& tri : mesh.triangles)
        worst = std::max(worst, 1.0 - dot(geometricNormal(mesh, tri), position(mesh, tri[0])));
    EXPECT_LT(worst, kMaxSilhouetteError);
    EXPECT_GT(worst, 0.0);
    const Bounds3f b = bounds(mesh);
    for (int axis = 0; axis < 3; ++axis) {
        EXPECT_LE(b.upper[axis], 1.0f);
        EXPECT_GE(b.upper[axis], 1.0f - kMaxSilhouetteError);
        EXPECT_GE(b.lower[axis], -1.0f);
        EXPECT_LE(b.lower[axis], -1.0f + kMaxSilhouetteError);
    }
}

TEST(Shapes, SphereAreaIsWithinTheTessellationError) {
    // An inscribed convex polyhedron within eps of the sphere has an area between the spheres
    // of radius 1 - eps and 1.
    const double area = surfaceArea(makeSphere());
    EXPECT_LT(area, 4 * kPi);
    EXPECT_GT(area, 4 * kPi * (1 - kMaxSilhouetteError) * (1 - kMaxSilhouetteError));
}

TEST(Shapes, SphereTrianglesAreEvenlySized) {
    const TriangleMesh mesh = makeSphere();
    double smallest = 1e9, largest = 0;
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        smallest = std::min(smallest, triangleArea(mesh, i));
        largest = std::max(largest, triangleArea(mesh, i));
    }
    EXPECT_LT(largest / smallest, 2.0);
}

TEST(Shapes, SphereIsClosedWithOutwardNormals) {
    const TriangleMesh mesh = makeSphere();
    expectClosed(mesh);
    expectOutwardNormals(mesh);
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        EXPECT_NEAR(mesh.normals[i].x, mesh.positions[i].x, 1e-7);
        EXPECT_NEAR(mesh.normals[i].y, mesh.positions[i].y, 1e-7);
        EXPECT_NEAR(mesh.normals[i].z, mesh.positions[i].z, 1e-7);
    }
}

TEST(Shapes, SphereUvsAreLongitudeAndLatitudeWithoutWrapping) {
    const TriangleMesh mesh = makeSphere();
    int wrong = 0;
    for (const Triangle& tri : mesh.triangles) {
        // The uv interpolated at the centroid must match the centroid direction's own uv: a
        // triangle interpolating across the seam would be off by about 1/2 in u.
        Vec2 uv{0, 0};
        for (std::uint32_t i : tri) uv = uv + Vec2(mesh.uvs[i].x, mesh.uvs[i].y) * (1.0 / 3.0);
        const Vec3 d = normalize(centroid(mesh, tri));
        const double v = 0.5 + std::asin(d.y) / kPi;
        double u = std::atan2(-d.z, d.x) / (2 * kPi);
        u -= std::floor(u);
        double du = std::abs(uv.x - u);
        du = std::min(du, 1 - du);
        // u is meaningless at the poles, so skip the pole triangles for u.
        if (std::abs(uv.y - v) > 0.01 || (std::abs(d.y) < 0.99 && du > 0.01)) ++wrong;
    }
    EXPECT_EQ(wrong, 0);
}

TEST(Shapes, BoxIsTheClosedUnitCube) {
    const TriangleMesh mesh = makeBox();
    EXPECT_EQ(mesh.triangles.size(), 12u);
    EXPECT_EQ(mesh.positions.size(), 24u);
    EXPECT_DOUBLE_EQ(surfaceArea(mesh), 6.0);
    const Bounds3f b = bounds(mesh);
    EXPECT_EQ(b.lower, Vec3f(-0.5f, -0.5f, -0.5f));
    EXPECT_EQ(b.upper, Vec3f(0.5f, 0.5f, 0.5f));
    expectClosed(mesh);
    expectOutwardNormals(mesh);
    for (const Triangle& tri : mesh.triangles)
        for (std::uint32_t i : tri) {
            // Flat: each vertex normal is its face's normal, which is an axis.
            EXPECT_EQ(Vec3(mesh.normals[i]), geometricNormal(mesh, tri));
            EXPECT_TRUE(mesh.uvs[i].x == 0 || mesh.uvs[i].x == 1);
            EXPECT_TRUE(mesh.uvs[i].y == 0 || mesh.uvs[i].y == 1);
        }
}

TEST(Shapes, BoxSideFacesAreUpright) {
    const TriangleMesh mesh = makeBox();
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        if (mesh.normals[i].y == 0) {
            EXPECT_EQ(mesh.uvs[i].y, mesh.positions[i].y + 0.5f);
        }
    }
}

TEST(Shapes, RectangleIsTheUnitSquareFacingUp) {
    const TriangleMesh mesh = makeRectangle();
    EXPECT_EQ(mesh.triangles.size(), 2u);
    EXPECT_DOUBLE_EQ(surfaceArea(mesh), 1.0);
    const Bounds3f b = bounds(mesh);
    EXPECT_EQ(b.lower, Vec3f(-0.5f, 0.0f, -0.5f));
    EXPECT_EQ(b.upper, Vec3f(0.5f, 0.0f, 0.5f));
    for (const Triangle& tri : mesh.triangles) EXPECT_EQ(geometricNormal(mesh, tri), Vec3(0, 1, 0));
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        EXPECT_EQ(mesh.normals[i], Vec3f(0, 1, 0));
        EXPECT_EQ(mesh.uvs[i].x, mesh.positions[i].x + 0.5f);
        EXPECT_EQ(mesh.uvs[i].y, 0.5f - mesh.positions[i].z);
    }
}

TEST(Shapes, DiskIsTheUnitDiskFacingUpWithinTheTessellationError) {
    const TriangleMesh mesh = makeDisk();
    const double eps = 1 - std::cos(kPi / kDiskSegments);
    EXPECT_LT(eps, kMaxSilhouetteError);
    const double area = surfaceArea(mesh);
    EXPECT_LT(area, kPi);
    EXPECT_GT(area, kPi * (1 - eps) * (1 - eps));
    for (const Triangle& tri : mesh.triangles) EXPECT_NEAR(dot(geometricNormal(mesh, tri), Vec3(0, 1, 0)), 1.0, 1e-12);
    for (std::size_t i = 1; i < mesh.positions.size(); ++i) {
        const Vec3f p = mesh.positions[i];
        EXPECT_NEAR(length(Vec3(p)), 1.0, 1e-7);
        EXPECT_EQ(p.y, 0.0f);
        EXPECT_FLOAT_EQ(mesh.uvs[i].x, (p.x + 1) / 2);
        EXPECT_FLOAT_EQ(mesh.uvs[i].y, (1 - p.z) / 2);
    }
    const Bounds3f b = bounds(mesh);
    EXPECT_FLOAT_EQ(b.upper.x, 1.0f);
    EXPECT_FLOAT_EQ(b.lower.x, -1.0f);
}

}  // namespace
}  // namespace versor
