#include "renderer/geometry/polygon_triangulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace versor {
namespace {

using Triangles = std::vector<std::array<std::uint32_t, 3>>;

// Checks a triangulation of a simple polygon: n - 2 triangles, each wound like the polygon
// (positive area along its normal), together covering exactly the polygon's area.
void expectTiles(const std::vector<Vec3>& p, const Triangles& triangles) {
    ASSERT_EQ(triangles.size(), p.size() - 2);
    const Vec3 n = polygonNormal(p);
    const double area = length(n) / 2;
    const Vec3 unit = normalize(n);
    double sum = 0;
    for (const auto& t : triangles) {
        const double signedArea = dot(cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]), unit) / 2;
        EXPECT_GT(signedArea, 0.0) << "a triangle is wound against the polygon";
        sum += std::abs(signedArea);
    }
    // Overlapping or outside triangles would sum to more than the polygon.
    EXPECT_NEAR(sum, area, 1e-9 * area);
}

std::vector<Vec3> inXy(std::initializer_list<std::pair<double, double>> points) {
    std::vector<Vec3> p;
    for (const auto& [x, y] : points) p.push_back({x, y, 0});
    return p;
}

TEST(PolygonTriangulation, TriangleIsItself) {
    EXPECT_EQ(triangulatePolygon(inXy({{0, 0}, {1, 0}, {0, 1}})), (Triangles{{0, 1, 2}}));
}

TEST(PolygonTriangulation, ConvexQuadTakesTheShorterDiagonal) {
    // Diagonal 1-3 (length 1) is shorter than 0-2 (length 3).
    const auto p = inXy({{0, 0}, {1.5, -0.5}, {3, 0}, {1.5, 0.5}});
    EXPECT_EQ(triangulatePolygon(p), (Triangles{{0, 1, 3}, {1, 2, 3}}));
    const auto q = inXy({{0, 0}, {1, 0}, {1, 1}, {0, 1.2}});
    EXPECT_EQ(triangulatePolygon(q), (Triangles{{0, 1, 2}, {0, 2, 3}}));
}

TEST(PolygonTriangulation, ConcaveQuadSplitsAtItsReflexCorner) {
    // An arrowhead with the reflex corner 3: the shorter diagonal 0-2 runs outside it.
    const auto p = inXy({{0, 0}, {4, 1}, {0, 2}, {1, 1}});
    const Triangles t = triangulatePolygon(p);
    expectTiles(p, t);
    for (const auto& tri : t) EXPECT_TRUE(tri[0] == 3 || tri[1] == 3 || tri[2] == 3);
}

TEST(PolygonTriangulation, ConcavePolygonsAreEarClipped) {
    // A "U": eight corners, two reflex.
    const auto u = inXy({{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}});
    expectTiles(u, triangulatePolygon(u));
}

TEST(PolygonTriangulation, WorksInAnyPlaneAndEitherOrientation) {
    // The U above, turned into a tilted plane and mirrored so it runs clockwise about +z.
    const auto flat = inXy({{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}});
    std::vector<Vec3> p;
    for (auto it = flat.rbegin(); it != flat.rend(); ++it)
        p.push_back({it->x, 0.3 * it->x + 0.5 * it->y, -0.8 * it->y});
    expectTiles(p, triangulatePolygon(p));
}

TEST(PolygonTriangulation, RandomStarShapedPolygonsAreTiledExactly) {
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> radius(0.2, 1.0), jitter(0.1, 0.9);
    for (int polygon = 0; polygon < 200; ++polygon) {
        // Corners at increasing angles round the centre with random radii: simple, often concave.
        const int n = 5 + polygon % 20;
        std::vector<Vec3> p;
        for (int k = 0; k < n; ++k) {
            const double angle = 2 * std::numbers::pi * (k + jitter(rng)) / n, r = radius(rng);
            p.push_back({r * std::cos(angle), r * std::sin(angle), 0});
        }
        expectTiles(p, triangulatePolygon(p));
    }
}

TEST(PolygonTriangulation, DegeneratePolygonIsFannedNotDropped) {
    const auto p = inXy({{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}});
    EXPECT_EQ(triangulatePolygon(p).size(), 3u);
}

TEST(PolygonTriangulation, NewellNormalIsTwiceTheVectorArea) {
    const Vec3 n = polygonNormal(inXy({{0, 0}, {2, 0}, {2, 1}, {0, 1}}));
    EXPECT_EQ(n, Vec3(0, 0, 4));
}

}  // namespace
}  // namespace versor
