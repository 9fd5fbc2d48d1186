// Generated tangents: along increasing u, orthogonal to the normal, with the handedness of the uv
// layout, a mirrored-uv seam split so that neither side cancels the other.
#include <gtest/gtest.h>

#include <cmath>

#include "renderer/core/error.h"
#include "renderer/geometry/shapes.h"
#include "renderer/geometry/tangent_generation.h"

namespace versor {
namespace {

void expectNear(const Vec3f& a, const Vec3f& b, float tolerance = 1e-6f) {
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
    EXPECT_NEAR(a.z, b.z, tolerance);
}

// The rectangle has u = x + 1/2 and v = 1/2 - z facing +y: tangent +x, and cross(+y, +x) = -z is
// the direction of increasing v, so the sign is +1.
TEST(TangentGeneration, AlongUWithTheHandednessOfTheLayout) {
    TriangleMesh mesh = makeRectangle();
    generateTangents(mesh);
    ASSERT_EQ(mesh.tangents.size(), 4u);
    EXPECT_EQ(mesh.positions.size(), 4u) << "nothing to split";
    for (const VertexTangent& t : mesh.tangents) {
        expectNear(t.direction, {1, 0, 0});
        EXPECT_EQ(t.sign, 1.0f);
    }
    validate(mesh);
}

// On the sphere every tangent is orthogonal to its normal and unit, and along the direction of
// increasing longitude (u grows counter-clockwise seen from +y).
TEST(TangentGeneration, OrthogonalToTheNormalAndUnit) {
    TriangleMesh mesh = makeSphere();
    generateTangents(mesh);
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        const Vec3f& t = mesh.tangents[v].direction;
        const Vec3f n = normalize(mesh.normals[v]);
        EXPECT_NEAR(dot(t, n), 0.0f, 1e-5f);
        EXPECT_NEAR(length(t), 1.0f, 1e-5f);
        const Vec3f& p = mesh.positions[v];
        if (std::abs(p.y) < 0.9f) {
            // d/du of (cos phi, ., -sin phi) for phi = 2 pi u: (-sin phi, ., -cos phi) = (z, ., -x).
            EXPECT_GT(dot(t, Vec3f{p.z, 0, -p.x}), 0.0f) << v;
        }
    }
}

// Two quads in the xz plane facing +y share their seam at x = 0; the right one's u is mirrored.
// The seam's two vertices are split (one copy per handedness) and each side keeps its own
// tangent: +x with sign +1 on the left, -x with sign -1 on the right.
TEST(TangentGeneration, AMirroredSeamIsSplitPerHandedness) {
    TriangleMesh mesh;
    mesh.name = "mirrored";
    // x = -1, 0, 1 at z = 1 (front) and z = -1 (back); v = (1 - z) / 2 as the rectangle's.
    mesh.positions = {{-1, 0, 1}, {0, 0, 1}, {1, 0, 1}, {-1, 0, -1}, {0, 0, -1}, {1, 0, -1}};
    mesh.normals.assign(6, {0, 1, 0});
    mesh.uvs = {{0, 0}, {1, 0}, {0, 0}, {0, 1}, {1, 1}, {0, 1}};
    // Colours that tell the vertices apart, which the copies must keep.
    for (int i = 0; i < 6; ++i) mesh.colors.push_back({float(i), 1, 0});
    mesh.triangles = {{0, 1, 4}, {0, 4, 3}, {1, 2, 5}, {1, 5, 4}};
    const TriangleMesh original = mesh;
    generateTangents(mesh);
    ASSERT_EQ(mesh.positions.size(), 8u) << "the two seam vertices split";
    ASSERT_EQ(mesh.tangents.size(), 8u);
    ASSERT_EQ(mesh.colors.size(), 8u);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k)
            EXPECT_EQ(mesh.colors[mesh.triangles[t][k]], original.colors[original.triangles[t][k]]) << t << ", " << k;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const bool right = t >= 2;
        for (std::uint32_t v : mesh.triangles[t]) {
            expectNear(mesh.tangents[v].direction, right ? Vec3f{-1, 0, 0} : Vec3f{1, 0, 0});
            EXPECT_EQ(mesh.tangents[v].sign, right ? -1.0f : 1.0f) << "triangle " << t;
            const Vec3f bitangent = cross(mesh.normals[v], mesh.tangents[v].direction) * mesh.tangents[v].sign;
            expectNear(bitangent, {0, 0, -1});  // increasing v on both sides
        }
    }
    validate(mesh);
}

TEST(TangentGeneration, NeedsTextureCoordinates) {
    TriangleMesh mesh = makeRectangle();
    mesh.uvs.clear();
    try {
        generateTangents(mesh);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("rectangle"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("texture coordinates"), std::string::npos) << e.what();
    }
}

TEST(TangentGeneration, ValidateRefusesABadSign) {
    TriangleMesh mesh = makeRectangle();
    generateTangents(mesh);
    mesh.tangents[2].sign = 0.5f;
    EXPECT_THROW(validate(mesh), Error);
    mesh.tangents.pop_back();
    EXPECT_THROW(validate(mesh), Error);
}

}  // namespace
}  // namespace versor
