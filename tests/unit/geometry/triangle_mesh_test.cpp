#include "renderer/geometry/triangle_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "renderer/core/error.h"

namespace versor {
namespace {

TriangleMesh oneTriangle() {
    TriangleMesh mesh;
    mesh.name = "tri";
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    mesh.triangles = {{0, 1, 2}};
    return mesh;
}

std::string validationError(const TriangleMesh& mesh) {
    try {
        validate(mesh);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST(TriangleMesh, ValidMeshPasses) {
    TriangleMesh mesh = oneTriangle();
    mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    mesh.uvs = {{0, 0}, {1, 0}, {0, 1}};
    mesh.materialSlots = {1};
    mesh.materialSlotNames = {"a", "b"};
    EXPECT_EQ(validationError(mesh), "");
}

TEST(TriangleMesh, IndexOutOfRangeNamesMeshAndTriangle) {
    TriangleMesh mesh = oneTriangle();
    mesh.triangles.push_back({0, 2, 3});
    EXPECT_EQ(validationError(mesh), "mesh \"tri\": triangle 1 uses vertex 3, but there are only 3 vertices");
}

TEST(TriangleMesh, NonFinitePositionIsAnError) {
    TriangleMesh mesh = oneTriangle();
    mesh.positions[1].y = std::numeric_limits<float>::quiet_NaN();
    EXPECT_NE(validationError(mesh).find("mesh \"tri\": position 1 is"), std::string::npos);
    mesh.positions[1].y = 1e19f;
    EXPECT_NE(validationError(mesh).find("position 1"), std::string::npos);
}

TEST(TriangleMesh, AttributeCountsMustMatchTheVertices) {
    TriangleMesh mesh = oneTriangle();
    mesh.normals = {{0, 0, 1}};
    EXPECT_NE(validationError(mesh).find("1 normals for 3 vertices"), std::string::npos);
    mesh = oneTriangle();
    mesh.uvs = {{0, 0}, {0, 0}, {0, std::nanf("")}};
    EXPECT_NE(validationError(mesh).find("uv 2 is not finite"), std::string::npos);
}

TEST(TriangleMesh, MaterialSlotsMustExist) {
    TriangleMesh mesh = oneTriangle();
    mesh.materialSlots = {1};
    EXPECT_NE(validationError(mesh).find("triangle 0 uses material slot 1, but the mesh has 1 slot(s)"),
              std::string::npos);
    mesh.materialSlots = {0, 0};
    EXPECT_NE(validationError(mesh).find("2 material slots for 1 triangles"), std::string::npos);
}

TEST(TriangleMesh, EmptyMeshIsAnError) {
    TriangleMesh mesh;
    mesh.name = "nothing";
    EXPECT_EQ(validationError(mesh), "mesh \"nothing\": has no triangles");
}

TEST(TriangleMesh, BoundsAndAreaOfOneTriangle) {
    TriangleMesh mesh = oneTriangle();
    mesh.positions.push_back({5, 5, 5});  // unused: not in the bounds
    const Bounds3f b = bounds(mesh);
    EXPECT_EQ(b.lower, Vec3f(0, 0, 0));
    EXPECT_EQ(b.upper, Vec3f(1, 1, 0));
    EXPECT_DOUBLE_EQ(surfaceArea(mesh), 0.5);
}

}  // namespace
}  // namespace versor
