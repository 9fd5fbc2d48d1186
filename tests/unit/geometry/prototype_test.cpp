#include "renderer/geometry/prototype.h"

#include <gtest/gtest.h>

#include "renderer/geometry/device.h"

namespace versor {
namespace {

// One triangle in the z = 0 plane (face normal +z, doubled area 4) with the given vertex normals.
TriangleMesh triangleWithNormals(std::vector<Vec3f> normals) {
    TriangleMesh mesh;
    mesh.name = "triangle";
    mesh.positions = {{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}};
    mesh.normals = std::move(normals);
    mesh.triangles = {{0, 1, 2}};
    return mesh;
}

bool shadesFlat(std::vector<Vec3f> normals) {
    Device device;
    const Prototype prototype(device, triangleWithNormals(std::move(normals)));
    return prototype.triangleRecord(0).shadesFlat;
}

TEST(Prototype, TriangleRecordHoldsTheRoundedFaceNormalAndTheSlot) {
    Device device;
    TriangleMesh mesh;
    mesh.name = "two";
    // Off-grid coordinates, so the double cross product rounds to float.
    mesh.positions = {{0.1f, 0.2f, 0.3f}, {1.7f, -0.3f, 0.9f}, {0.4f, 1.1f, -0.6f}, {2.3f, 1.9f, 0.7f}};
    mesh.triangles = {{0, 1, 2}, {1, 3, 2}};
    mesh.materialSlots = {1, 0};
    mesh.materialSlotNames = {"a", "b"};
    const Prototype prototype(device, mesh);
    for (std::uint32_t i = 0; i < 2; ++i) {
        const Triangle& t = mesh.triangles[i];
        const Vec3 p0(mesh.positions[t[0]]), p1(mesh.positions[t[1]]), p2(mesh.positions[t[2]]);
        EXPECT_EQ(prototype.triangleRecord(i).faceNormal, Vec3f(cross(p1 - p0, p2 - p0)));
        EXPECT_EQ(prototype.triangleRecord(i).materialSlot, mesh.materialSlot(i));
        // Without vertex normals every face shades with its geometric normal.
        EXPECT_TRUE(prototype.triangleRecord(i).shadesFlat);
    }
    EXPECT_EQ(prototype.triangleRecord(0).materialSlot, 1u);
}

TEST(Prototype, OnlyEqualVertexNormalsAlongTheFaceShadeFlat) {
    EXPECT_TRUE(shadesFlat({{0, 0, 2}, {0, 0, 2}, {0, 0, 2}}));
    // Opposite to the face: a hit flips the shading normal onto the geometric one anyway.
    EXPECT_TRUE(shadesFlat({{0, 0, -1}, {0, 0, -1}, {0, 0, -1}}));
    // Zero normals interpolate to zero, which a hit replaces by the geometric normal.
    EXPECT_TRUE(shadesFlat({{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}));
    // Tilted by 1e-5 radians: not the face's direction.
    EXPECT_FALSE(shadesFlat({{1e-5f, 0, 1}, {1e-5f, 0, 1}, {1e-5f, 0, 1}}));
    // Parallel to the face but not all equal: smooth shading interpolates them.
    EXPECT_FALSE(shadesFlat({{0, 0, 1}, {0, 0, 1}, {0, 0, 2}}));
    EXPECT_FALSE(shadesFlat({{0, 0, 1}, {0.1f, 0, 1}, {0, 0, 1}}));
}

}  // namespace
}  // namespace versor
