#include "renderer/geometry/instanced_scene.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "renderer/core/error.h"
#include "renderer/geometry/shapes.h"

namespace versor {
namespace {

Mat4 translation(const Vec3& t) { return Mat4::affine(Mat3::identity(), t); }

Mat4 scaleThenTranslate(const Vec3& s, const Vec3& t) {
    return Mat4::affine(Mat3{{{{s.x, 0, 0}, {0, s.y, 0}, {0, 0, s.z}}}}, t);
}

Mat3 rotationZ(double radians) {
    const double c = std::cos(radians), s = std::sin(radians);
    return Mat3{{{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}}};
}

Mat3 scale(const Vec3& s) { return Mat3{{{{s.x, 0, 0}, {0, s.y, 0}, {0, 0, s.z}}}}; }

const Vec3f kDown{0, 0, -1};

// A sphere, a rotated and stretched box and a smaller sphere, committed; their centres.
const std::array<Vec3f, 3> kThreeInstanceCentres = {{{0, 0, 0}, {3, 0, 0}, {-2, 1, 0}}};

void addThreeInstances(InstancedScene& scene) {
    const PrototypeId sphere = scene.addPrototype(makeSphere());
    const PrototypeId box = scene.addPrototype(makeBox());
    scene.addInstance(sphere, translation({0, 0, 0}), "a");
    scene.addInstance(box, Mat4::affine(rotationZ(0.3) * scale({2, 1, 1}), {3, 0, 0}), "b");
    scene.addInstance(sphere, scaleThenTranslate({0.5, 0.5, 0.5}, {-2, 1, 0}), "c");
    scene.commit();
}

// Shoots `rays` rays at `centre` from random points 20 away and expects each to hit the
// instance of `prototype` placed by m (det > 0) with the world triangle's own winding normal
// (no inverse transpose involved) as its geometric normal, at a point on that triangle.
void expectWorldWindingNormals(const InstancedScene& scene, PrototypeId prototype, const Mat4& m, const Vec3& centre,
                               int rays, std::mt19937& rng) {
    const TriangleMesh& mesh = scene.prototypeMesh(prototype);
    std::uniform_real_distribution<double> uniform(-1, 1);
    for (int i = 0; i < rays; ++i) {
        const Vec3 from = normalize(Vec3(uniform(rng), uniform(rng), uniform(rng))) * 20.0 + centre;
        const auto hit = scene.intersect({Vec3f(from), Vec3f(centre - from)}, 0, 1);
        ASSERT_TRUE(hit);
        const Triangle& tri = mesh.triangles[hit->primitive];
        const Vec3 p0 = transformPoint(m, Vec3(mesh.positions[tri[0]]));
        const Vec3 p1 = transformPoint(m, Vec3(mesh.positions[tri[1]]));
        const Vec3 p2 = transformPoint(m, Vec3(mesh.positions[tri[2]]));
        const Vec3 expected = normalize(cross(p1 - p0, p2 - p0));
        EXPECT_LT(length(Vec3(hit->geometricNormal) - expected), 1e-6);
        EXPECT_NEAR(dot(Vec3(hit->position) - p0, expected), 0.0, 1e-5);
    }
}

TEST(InstancedScene, TwoInstancesAreHitAtTheAnalyticDistance) {
    Device device;
    InstancedScene scene(device);
    const PrototypeId box = scene.addPrototype(makeBox());
    const InstanceId left = scene.addInstance(box, translation({-2, 0, 0}), "left");
    const InstanceId right = scene.addInstance(box, scaleThenTranslate({2, 2, 2}, {2, 0, 0}), "right");
    scene.commit();

    // Looking down -z from z = 10: the left box's front face is at z = 0.5, the right's at 1.
    const auto hitLeft = scene.intersect({{-2.1f, 0.2f, 10}, kDown}, 0, 100);
    ASSERT_TRUE(hitLeft);
    EXPECT_EQ(hitLeft->instance, left);
    EXPECT_EQ(hitLeft->prototype, box);
    EXPECT_FLOAT_EQ(hitLeft->t, 9.5f);
    EXPECT_FLOAT_EQ(hitLeft->position.x, -2.1f);
    EXPECT_FLOAT_EQ(hitLeft->position.y, 0.2f);
    EXPECT_FLOAT_EQ(hitLeft->position.z, 0.5f);
    EXPECT_EQ(hitLeft->geometricNormal, Vec3f(0, 0, 1));
    EXPECT_EQ(hitLeft->shadingNormal, Vec3f(0, 0, 1));

    const auto hitRight = scene.intersect({{2.5f, -0.3f, 10}, kDown}, 0, 100);
    ASSERT_TRUE(hitRight);
    EXPECT_EQ(hitRight->instance, right);
    EXPECT_FLOAT_EQ(hitRight->t, 9.0f);
    EXPECT_FLOAT_EQ(hitRight->position.z, 1.0f);
    EXPECT_EQ(hitRight->geometricNormal, Vec3f(0, 0, 1));
    EXPECT_EQ(scene.instanceName(right), "right");
    EXPECT_EQ(scene.prototypeOf(right), box);
}

// One triangle in the z = 0 plane, its uvs half its size: 0.5 texture lengths per world length.
TriangleMesh halfSizeUvTriangle(bool withUvs) {
    TriangleMesh mesh;
    mesh.name = "triangle";
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    if (withUvs) mesh.uvs = {{0, 0}, {0.5f, 0}, {0, 0.5f}};
    mesh.triangles = {{0, 1, 2}};
    return mesh;
}

TEST(InstancedScene, UvLengthPerWorldLengthIsTheRootOfTheTrianglesAreaRatio) {
    Device device;
    InstancedScene scene(device);
    const PrototypeId textured = scene.addPrototype(halfSizeUvTriangle(true));
    scene.addInstance(textured, translation({0, 0, 0}), "as is");
    scene.addInstance(textured, scaleThenTranslate({2, 2, 2}, {10, 0, 0}), "twice the size");
    scene.addInstance(scene.addPrototype(halfSizeUvTriangle(false)), translation({20, 0, 0}), "no uvs");
    scene.commit();
    const auto asIs = scene.intersect({{0.2f, 0.2f, 10}, kDown}, 0, 100);
    const auto twice = scene.intersect({{10.2f, 0.2f, 10}, kDown}, 0, 100);
    const auto noUvs = scene.intersect({{20.2f, 0.2f, 10}, kDown}, 0, 100);
    ASSERT_TRUE(asIs && twice && noUvs);
    EXPECT_FLOAT_EQ(scene.uvLengthPerWorldLength(*asIs), 0.5f);
    EXPECT_FLOAT_EQ(scene.uvLengthPerWorldLength(*twice), 0.25f);
    EXPECT_EQ(scene.uvLengthPerWorldLength(*noUvs), 0.0f);
}

TEST(InstancedScene, MovingAnInstanceMovesTheHitWithoutRebuildingThePrototype) {
    Device device;
    InstancedScene scene(device);
    const PrototypeId box = scene.addPrototype(makeBox());
    const InstanceId id = scene.addInstance(box, translation({0, 0, 0}), "box");
    scene.commit();
    EXPECT_EQ(scene.prototypeBuildCount(), 1u);
    const Ray ray{{3, 0, 10}, kDown};
    EXPECT_FALSE(scene.intersect(ray, 0, 100));

    // A 100-frame sequence sliding the box under the ray and past it.
    for (int frame = 0; frame <= 100; ++frame) {
        const double x = 6.0 * frame / 100;
        scene.setInstanceTransform(id, translation({x, 0, -double(frame) / 10}));
        scene.commit();
        const auto hit = scene.intersect(ray, 0, 100);
        ASSERT_EQ(hit.has_value(), std::abs(x - 3) < 0.5) << "frame " << frame;
        if (hit) {
            EXPECT_FLOAT_EQ(hit->t, 9.5f + float(frame) / 10) << "frame " << frame;
        }
    }
    EXPECT_EQ(scene.prototypeBuildCount(), 1u);
    EXPECT_EQ(scene.worldFromObject(id), translation({6, 0, -10}));
}

TEST(InstancedScene, QueriesBeforeCommitAreAnError) {
    Device device;
    InstancedScene scene(device);
    const InstanceId id = scene.addInstance(scene.addPrototype(makeBox()), translation({}), "box");
    EXPECT_THROW(scene.intersect({{0, 0, 10}, kDown}, 0, 100), Error);
    scene.commit();
    EXPECT_TRUE(scene.intersect({{0, 0, 10}, kDown}, 0, 100));
    scene.setInstanceTransform(id, translation({1, 0, 0}));
    EXPECT_THROW(scene.occluded({0, 0, 10}, kDown, 100), Error);
}

// A still object of an animated scene is placed every frame where it already is: that changes
// nothing, so the scene stays committed (no rebuild), while a move of a single bit needs a commit.
TEST(InstancedScene, PlacingAnInstanceWhereItIsNeedsNoCommit) {
    Device device;
    InstancedScene scene(device);
    const PrototypeId box = scene.addPrototype(makeBox());
    const Mat4 where = Mat4::affine(rotationZ(0.3), {0.1, 0, 0});
    const InstanceId id = scene.addInstance(box, where, "box");
    scene.commit();
    scene.setInstanceTransform(id, where);
    const auto hit = scene.intersect({{0, 0, 10}, kDown}, 0, 100);
    ASSERT_TRUE(hit);
    EXPECT_FLOAT_EQ(hit->t, 9.5f);
    Mat4 nudged = where;
    nudged.m[0][3] = std::nextafter(nudged.m[0][3], 1.0);
    scene.setInstanceTransform(id, nudged);
    EXPECT_THROW(scene.intersect({{0, 0, 10}, kDown}, 0, 100), Error);
    scene.commit();
    EXPECT_EQ(scene.worldFromObject(id), nudged);
    // A moving instance given its first step's matrix becomes static: that is a change.
    scene.setInstanceMotion(id, std::vector<TrsTransform>{{{0, 0, 0}, Quaternion::identity(), {1, 1, 1}},
                                                          {{1, 0, 0}, Quaternion::identity(), {1, 1, 1}}});
    scene.commit();
    scene.setInstanceTransform(id, translation({0, 0, 0}));
    EXPECT_FALSE(scene.isMoving(id));
    EXPECT_THROW(scene.intersect({{0, 0, 10}, kDown}, 0, 100), Error);
}

// A small prototype's world triangles are placed at the commit: one moved there is hit exactly
// (to the bit: distance, point, normals, coordinate scale) as one added there, not where it was.
TEST(InstancedScene, MovedSmallPrototypeIsHitAsIfAddedWhereItIs) {
    const Mat4 there = Mat4::affine(rotationZ(0.4) * scale({1.5, 1.5, 1.5}), {0.3, -0.2, 0.1});
    Device device;
    InstancedScene moved(device), added(device);
    const InstanceId id = moved.addInstance(moved.addPrototype(makeBox()), translation({0, 0, 0}), "box");
    moved.commit();
    moved.setInstanceTransform(id, there);
    moved.commit();
    added.addInstance(added.addPrototype(makeBox()), there, "box");
    added.commit();
    int hits = 0;
    for (int i = 0; i < 49; ++i) {
        const Ray ray{{-1.2f + 0.4f * float(i % 7), -1.2f + 0.4f * float(i / 7), 10}, kDown};
        const auto a = moved.intersect(ray, 0, 100), b = added.intersect(ray, 0, 100);
        ASSERT_EQ(a.has_value(), b.has_value()) << "ray " << i;
        if (!a) continue;
        ++hits;
        EXPECT_EQ(a->t, b->t) << "ray " << i;
        EXPECT_EQ(a->primitive, b->primitive) << "ray " << i;
        EXPECT_EQ(a->position, b->position) << "ray " << i;
        EXPECT_EQ(a->geometricNormal, b->geometricNormal) << "ray " << i;
        EXPECT_EQ(a->shadingNormal, b->shadingNormal) << "ray " << i;
        EXPECT_EQ(a->coordinateScale, b->coordinateScale) << "ray " << i;
        // On the box's top face where it is now: 0.75 above its centre, which is at z = 0.1.
        EXPECT_FLOAT_EQ(a->t, 10.0f - 0.85f) << "ray " << i;
    }
    EXPECT_GT(hits, 10);
}

TEST(InstancedScene, SingularTransformIsAnErrorNamingTheInstance) {
    Device device;
    InstancedScene scene(device);
    const PrototypeId box = scene.addPrototype(makeBox());
    try {
        scene.addInstance(box, scaleThenTranslate({1, 0, 1}, {}), "flattened");
        FAIL() << "a zero scale was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("instance \"flattened\": transform is singular"), std::string::npos)
            << e.what();
    }
    EXPECT_EQ(scene.instanceCount(), 0u);

    const InstanceId id = scene.addInstance(box, translation({}), "crate");
    scene.commit();
    EXPECT_THROW(scene.setInstanceTransform(id, scaleThenTranslate({0, 0, 0}, {})), Error);
    Mat4 notFinite = translation({});
    notFinite.m[0][3] = std::nan("");
    EXPECT_THROW(scene.setInstanceTransform(id, notFinite), Error);
    // Rows 0 and 1 equal: rank 2 without any zero scale.
    Mat4 dependent = translation({});
    dependent.m[1] = {1, 0, 0, 0};
    EXPECT_THROW(scene.setInstanceTransform(id, dependent), Error);
    // The failed calls left the instance where it was, and committed.
    EXPECT_EQ(scene.worldFromObject(id), translation({}));
    EXPECT_TRUE(scene.intersect({{0, 0, 10}, kDown}, 0, 100));
}

TEST(InstancedScene, TransformBeyondEmbreesRangeIsAnError) {
    Device device;
    InstancedScene scene(device);
    const PrototypeId box = scene.addPrototype(makeBox());
    try {
        scene.addInstance(box, scaleThenTranslate({1e19, 1, 1}, {}), "galaxy");
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(
            std::string(e.what()).find("instance \"galaxy\": transform places the object at coordinates beyond 1e18"),
            std::string::npos)
            << e.what();
    }
    EXPECT_THROW(scene.addInstance(box, translation({0, -5e18, 0}), "far"), Error);
    Mat4 huge = translation({});
    huge.m[2][3] = 1e39;  // beyond float
    EXPECT_THROW(scene.addInstance(box, huge, "overflow"), Error);
}

TEST(InstancedScene, TinyButRegularScaleIsAccepted) {
    Device device;
    InstancedScene scene(device);
    const PrototypeId box = scene.addPrototype(makeBox());
    scene.addInstance(box, scaleThenTranslate({1e-6, 1e-6, 1e-6}, {}), "dust");
    scene.commit();
    const auto hit = scene.intersect({{0, 0, 1}, kDown}, 0, 10);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->t, 1 - 0.5e-6, 1e-7);
}

TEST(InstancedScene, NonUniformScaleGivesTheEllipsoidNormal) {
    Device device;
    InstancedScene scene(device);
    // worldFromObject = T R S with S = diag(1, 4, 1): the ellipsoid |S^-1 R^T (p - c)| = 1,
    // whose normal is the gradient R S^-2 R^T (p - c), evaluated here without any matrix inverse.
    const Vec3 centre{0.5, -1, 2};
    const Mat3 r = rotationZ(0.5);
    const PrototypeId sphere = scene.addPrototype(makeSphere());
    scene.addInstance(sphere, Mat4::affine(r * scale({1, 4, 1}), centre), "ellipsoid");
    scene.commit();

    std::mt19937 rng(7);
    std::uniform_real_distribution<double> uniform(-1, 1);
    int hits = 0;
    double worstShading = 0, worstGeometric = 0;
    for (int i = 0; i < 500; ++i) {
        const Vec3 from = centre + normalize(Vec3(uniform(rng), uniform(rng), uniform(rng))) * 10.0;
        const Vec3 to = centre + r * Vec3(uniform(rng), 4 * uniform(rng), uniform(rng)) * 0.5;
        const auto hit = scene.intersect({Vec3f(from), Vec3f(normalize(to - from))}, 0, 100);
        ASSERT_TRUE(hit);
        ++hits;
        const Vec3 d = Vec3(hit->position) - centre;
        // q = R^T d, gradient = R (q.x, q.y / 16, q.z).
        const Mat3 rt = transpose(r);
        const Vec3 q = rt * d;
        const Vec3 analytic = normalize(r * Vec3(q.x, q.y / 16, q.z));
        worstShading = std::max(worstShading, length(Vec3(hit->shadingNormal) - analytic));
        worstGeometric = std::max(worstGeometric, length(Vec3(hit->geometricNormal) - analytic));
        EXPECT_NEAR(length(Vec3(hit->shadingNormal)), 1.0, 1e-6);
        EXPECT_NEAR(length(Vec3(hit->geometricNormal)), 1.0, 1e-6);
    }
    EXPECT_EQ(hits, 500);
    // The sphere's vertex normals are its positions, so the interpolated normal is the exact
    // gradient at the hit point up to float rounding.
    EXPECT_LT(worstShading, 1e-5);
    // Facet normals differ from the smooth surface by at most about a facet's angular size,
    // stretched 4x; a plain linear-part transform would be off by far more.
    EXPECT_LT(worstGeometric, 0.1);
}

TEST(InstancedScene, GeometricNormalIsTheTransformedTriangleNormal) {
    Device device;
    InstancedScene scene(device);
    const Mat4 m = Mat4::affine(rotationZ(1.0) * scale({3, 0.5, 2}), {1, 2, 3});
    const PrototypeId sphere = scene.addPrototype(makeSphere());
    scene.addInstance(sphere, m, "blob");
    scene.commit();
    std::mt19937 rng(3);
    expectWorldWindingNormals(scene, sphere, m, {1, 2, 3}, 200, rng);
}

TEST(InstancedScene, SmallPrototypesWorldNormalsFollowTheInstanceWhenItMoves) {
    // A box has few enough triangles for its instance to keep them placed in the world; their
    // normals must be the transformed winding normals, and still be after the instance moves.
    Device device;
    InstancedScene scene(device);
    const PrototypeId box = scene.addPrototype(makeBox());
    ASSERT_LE(scene.prototypeMesh(box).triangles.size(), InstancedScene::kMaxPlacedTriangles);
    Mat4 m = Mat4::affine(rotationZ(1.0) * scale({3, 0.5, 2}), {1, 2, 3});
    const InstanceId id = scene.addInstance(box, m, "crate");
    std::mt19937 rng(4);
    scene.commit();
    expectWorldWindingNormals(scene, box, m, {1, 2, 3}, 100, rng);
    m = Mat4::affine(rotationZ(2.5) * scale({0.5, 2, 1}), {-4, 0, 1});
    scene.setInstanceTransform(id, m);
    scene.commit();
    expectWorldWindingNormals(scene, box, m, {-4, 0, 1}, 100, rng);
}

TEST(InstancedScene, SmallPrototypesHitsLieWithinAFewUlpsOfTheExactPointFarFromTheOrigin) {
    // The hit on a triangle placed in the world is interpolated from its world vertices in
    // float; ray offsets push by 256 ulps of each coordinate, so it must stay within a few.
    Device device;
    InstancedScene scene(device);
    const PrototypeId box = scene.addPrototype(makeBox());
    ASSERT_LE(scene.prototypeMesh(box).triangles.size(), InstancedScene::kMaxPlacedTriangles);
    const Vec3 centre{3000, -1500, 700};
    const Mat4 m = Mat4::affine(rotationZ(0.7) * scale({40, 25, 30}), centre);
    scene.addInstance(box, m, "crate");
    scene.commit();
    const TriangleMesh& mesh = scene.prototypeMesh(box);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> uniform(-1, 1);
    for (int i = 0; i < 200; ++i) {
        const Vec3 from = normalize(Vec3(uniform(rng), uniform(rng), uniform(rng))) * 200.0 + centre;
        const Vec3 to = centre + Vec3(uniform(rng), uniform(rng), uniform(rng)) * 10.0;
        const auto hit = scene.intersect({Vec3f(from), Vec3f(to - from)}, 0, 2);
        ASSERT_TRUE(hit);
        const Triangle& tri = mesh.triangles[hit->primitive];
        const double b1 = hit->barycentrics.x, b2 = hit->barycentrics.y;
        const Vec3 exact = transformPoint(m, Vec3(mesh.positions[tri[0]]) * (1 - b1 - b2) +
                                                 Vec3(mesh.positions[tri[1]]) * b1 + Vec3(mesh.positions[tri[2]]) * b2);
        for (int axis = 0; axis < 3; ++axis) {
            const double got = axis == 0 ? hit->position.x : axis == 1 ? hit->position.y : hit->position.z;
            const double want = axis == 0 ? exact.x : axis == 1 ? exact.y : exact.z;
            const double ulp = std::nextafter(float(std::abs(want)), INFINITY) - float(std::abs(want));
            EXPECT_LE(std::abs(got - want), 4 * ulp) << "axis " << axis << " of ray " << i;
        }
    }
}

TEST(InstancedScene, MirroredInstanceKeepsNormalsOutward) {
    Device device;
    InstancedScene scene(device);
    const PrototypeId sphere = scene.addPrototype(makeSphere());
    scene.addInstance(sphere, scaleThenTranslate({-1, 1, 1}, {0, 0, 0}), "mirror");
    scene.commit();
    for (const Vec3f from : {Vec3f{0.3f, 0.2f, 5}, Vec3f{5, 0.1f, 0}, Vec3f{-5, -0.4f, 0.2f}}) {
        const auto hit = scene.intersect({from, -from}, 0, 10);
        ASSERT_TRUE(hit);
        EXPECT_GT(dot(hit->geometricNormal, hit->position), 0.99f);
        EXPECT_GT(dot(hit->shadingNormal, hit->position), 0.99f);
    }
}

TEST(InstancedScene, UvsAreInterpolated) {
    Device device;
    InstancedScene scene(device);
    const PrototypeId rect = scene.addPrototype(makeRectangle());
    // Twice the size, lifted to y = 1: object (x, z) = world (x, z) / 2.
    scene.addInstance(rect, scaleThenTranslate({2, 2, 2}, {0, 1, 0}), "floor");
    scene.commit();
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> uniform(-0.99f, 0.99f);
    for (int i = 0; i < 100; ++i) {
        const float x = uniform(rng), z = uniform(rng);
        const auto hit = scene.intersect({{x, 5, z}, {0, -1, 0}}, 0, 10);
        ASSERT_TRUE(hit);
        EXPECT_FLOAT_EQ(hit->t, 4.0f);
        EXPECT_NEAR(scene.textureCoordinates(*hit).x, x / 2 + 0.5f, 1e-6f);
        EXPECT_NEAR(scene.textureCoordinates(*hit).y, 0.5f - z / 2, 1e-6f);
        EXPECT_EQ(hit->geometricNormal, Vec3f(0, 1, 0));
    }
}

TEST(InstancedScene, MeshWithoutNormalsOrUvsShadesFlat) {
    Device device;
    InstancedScene scene(device);
    TriangleMesh tri;
    tri.name = "bare";
    tri.positions = {{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}};
    tri.triangles = {{0, 1, 2}};
    scene.addInstance(scene.addPrototype(tri), translation({}), "bare");
    scene.commit();
    // From behind: the geometric normal still follows the winding (+z), it is not turned to the ray.
    const auto hit = scene.intersect({{0.1f, 0, -3}, {0, 0, 1}}, 0, 10);
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->geometricNormal, Vec3f(0, 0, 1));
    EXPECT_EQ(hit->shadingNormal, Vec3f(0, 0, 1));
    EXPECT_EQ(scene.textureCoordinates(*hit), Vec2f(0, 0));
    EXPECT_FLOAT_EQ(hit->t, 3.0f);
}

TEST(InstancedScene, ShadingNormalIsFlippedIntoTheGeometricHemisphere) {
    Device device;
    InstancedScene scene(device);
    TriangleMesh tri;
    tri.name = "inverted normals";
    tri.positions = {{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}};
    tri.normals = {{0.2f, 0, -1}, {0.2f, 0, -1}, {0.2f, 0, -1}};
    tri.triangles = {{0, 1, 2}};
    scene.addInstance(scene.addPrototype(tri), translation({}), "t");
    scene.commit();
    const auto hit = scene.intersect({{0, 0, 3}, kDown}, 0, 10);
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->geometricNormal, Vec3f(0, 0, 1));
    const Vec3f expected = Vec3f(normalize(Vec3(-0.2, 0, 1)));
    EXPECT_NEAR(hit->shadingNormal.x, expected.x, 1e-6f);
    EXPECT_NEAR(hit->shadingNormal.z, expected.z, 1e-6f);
}

TEST(InstancedScene, FlatShadedFaceShadesWithItsGeometricNormal) {
    // Equal vertex normals along the face (a box's or a rectangle's): the shading normal is the
    // geometric one, bit for bit, under a non-uniform scale and a rotation too.
    Device device;
    InstancedScene scene(device);
    TriangleMesh tri;
    tri.name = "flat";
    tri.positions = {{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}};
    tri.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    tri.triangles = {{0, 1, 2}};
    const PrototypeId flat = scene.addPrototype(tri);
    tri.name = "tilted";
    tri.normals = {{0.2f, 0, 1}, {0.2f, 0, 1}, {0.2f, 0, 1}};
    const PrototypeId tilted = scene.addPrototype(tri);
    const Mat3 linear = rotationZ(0.3) * Mat3{{{{1, 0.4, 0}, {0, 2, 0}, {0, 0, 0.5}}}};
    scene.addInstance(flat, Mat4::affine(linear, {0, 0, 0}), "flat");
    scene.addInstance(tilted, Mat4::affine(linear, {0, 0, -2}), "tilted");
    scene.commit();
    const auto hit = scene.intersect({{0.05f, 0.1f, 3}, kDown}, 0, 10);
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->instance, InstanceId{0});
    EXPECT_EQ(hit->shadingNormal, hit->geometricNormal);
    EXPECT_NEAR(hit->geometricNormal.z, 1.0f, 0.2f);
    // Tilted normals are still interpolated and transformed.
    const auto below = scene.intersect({{0.05f, 0.1f, -1}, kDown}, 0, 10);
    ASSERT_TRUE(below);
    EXPECT_EQ(below->instance, InstanceId{1});
    const Vec3 expected = normalize(transpose(inverse(linear)) * Vec3(0.2, 0, 1));
    EXPECT_NEAR(length(Vec3(below->shadingNormal) - expected), 0.0, 1e-6);
    EXPECT_GT(length(below->shadingNormal - below->geometricNormal), 0.1f);
}

TEST(InstancedScene, HitReportsTheMaterialSlot) {
    Device device;
    InstancedScene scene(device);
    TriangleMesh box = makeBox();
    box.materialSlotNames = {"sides", "front"};
    box.materialSlots.assign(box.triangles.size(), 0);
    // The third face added is +z (see makeBox).
    box.materialSlots[4] = box.materialSlots[5] = 1;
    scene.addInstance(scene.addPrototype(box), translation({}), "box");
    scene.commit();
    const auto front = scene.intersect({{0.1f, 0.1f, 5}, kDown}, 0, 10);
    const auto side = scene.intersect({{5, 0.1f, 0.1f}, {-1, 0, 0}}, 0, 10);
    ASSERT_TRUE(front && side);
    EXPECT_EQ(front->materialSlot, 1u);
    EXPECT_EQ(side->materialSlot, 0u);
    EXPECT_TRUE(front->primitive == 4 || front->primitive == 5);
}

TEST(InstancedScene, MissesReturnNothing) {
    Device device;
    InstancedScene scene(device);
    scene.addInstance(scene.addPrototype(makeBox()), translation({}), "box");
    scene.commit();
    EXPECT_FALSE(scene.intersect({{0, 0, 10}, {0, 0, 1}}, 0, 100));  // pointing away
    EXPECT_FALSE(scene.intersect({{0, 0, 10}, kDown}, 0, 9.4f));     // stops short
    EXPECT_FALSE(scene.intersect({{0, 0, 10}, kDown}, 10.6f, 100));  // starts past it
    // Starting inside the box, the back face is the first hit.
    const auto inside = scene.intersect({{0, 0, 10}, kDown}, 9.6f, 100);
    ASSERT_TRUE(inside);
    EXPECT_FLOAT_EQ(inside->t, 10.5f);
    EXPECT_EQ(inside->geometricNormal, Vec3f(0, 0, -1));
}

TEST(InstancedScene, DegenerateRaysMissInsteadOfReturningNaN) {
    Device device;
    InstancedScene scene(device);
    scene.addInstance(scene.addPrototype(makeBox()), translation({}), "box");
    scene.commit();
    const float nan = std::nanf("");
    // Traceable but hitting nothing.
    EXPECT_FALSE(scene.intersect({{0, 0, 10}, {0, 0, 0}}, 0, 100));
    EXPECT_FALSE(scene.intersect({{0, 0, 10}, kDown}, 20, 5));  // empty interval
    EXPECT_FALSE(scene.occluded({0, 0, 10}, {0, 0, 0}, 100));
    EXPECT_EQ(scene.invalidRayCount(), 0u);
    // Untraceable: Embree would abort on these; they miss and are counted instead.
    EXPECT_FALSE(scene.intersect({{0, 0, 10}, {nan, 0, -1}}, 0, 100));
    EXPECT_FALSE(scene.intersect({{nan, 0, 10}, kDown}, 0, 100));
    EXPECT_FALSE(scene.intersect({{0, 0, 1e30f}, kDown}, 0, 1e31f));
    EXPECT_FALSE(scene.intersect({{0, 0, 10}, kDown}, -1, 100));
    EXPECT_FALSE(scene.intersect({{0, 0, 10}, kDown}, 0, nan));
    EXPECT_FALSE(scene.occluded({0, 0, 10}, {nan, nan, nan}, 100));
    // Negative components count by their magnitude; -NaN and -inf are untraceable too.
    EXPECT_FALSE(scene.intersect({{-1e30f, 0, 10}, kDown}, 0, 100));
    EXPECT_FALSE(scene.occluded({0, 0, 10}, {0, -std::numeric_limits<float>::infinity(), 0}, 100));
    EXPECT_FALSE(scene.occluded({0, 0, 10}, {0, -nan, -1}, 100));
    EXPECT_EQ(scene.invalidRayCount(), 9u);
    // Just below Embree's limit is traceable (and misses: the box is far away).
    EXPECT_FALSE(scene.intersect({{0, 0, -1.8e18f}, kDown}, 0, 100));
    // So is a ray with every component of its origin just below it.
    EXPECT_FALSE(scene.intersect({{1.8e18f, -1.8e18f, 1.8e18f}, kDown}, 0, 100));
    EXPECT_FALSE(scene.occluded({1.8e18f, 1.8e18f, -1.8e18f}, {0, -1, 0}, 100));
    EXPECT_EQ(scene.invalidRayCount(), 9u);
    // Infinite tMax is fine.
    EXPECT_TRUE(scene.intersect({{0, 0, 10}, kDown}, 0, std::numeric_limits<float>::infinity()));
    EXPECT_TRUE(scene.occluded({0, 0, 10}, kDown, std::numeric_limits<float>::infinity()));
}

TEST(InstancedScene, EmptySceneMissesEverything) {
    Device device;
    InstancedScene scene(device);
    scene.commit();
    EXPECT_FALSE(scene.intersect({{0, 0, 0}, {1, 0, 0}}, 0, 1e30f));
    EXPECT_FALSE(scene.occluded({0, 0, 0}, {1, 0, 0}, 1e30f));
    EXPECT_TRUE(scene.bounds().isEmpty());
}

TEST(InstancedScene, OccludedAgreesWithIntersect) {
    Device device;
    InstancedScene scene(device);
    addThreeInstances(scene);
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> uniform(-4, 4), jitter(-1.2f, 1.2f), distance(0, 2);
    const std::array<Vec3f, 3>& centres = kThreeInstanceCentres;
    int hits = 0;
    for (int i = 0; i < 2000; ++i) {
        // Aimed near an instance, with tMax in units of the distance to the aim point.
        const Vec3f origin{uniform(rng), uniform(rng), uniform(rng) + 5};
        const Vec3f aim = centres[i % 3] + Vec3f{jitter(rng), jitter(rng), jitter(rng)};
        const Vec3f direction = aim - origin;
        const float tMax = distance(rng);
        const bool hit = scene.intersect({origin, direction}, 0, tMax).has_value();
        EXPECT_EQ(scene.occluded(origin, direction, tMax), hit) << "ray " << i;
        hits += hit;
    }
    // Both outcomes are well represented, so agreement means something.
    EXPECT_GT(hits, 300);
    EXPECT_LT(hits, 1700);
}

// Bundles like a pixel's camera rays: a common origin, directions within a small cone, aimed
// at the instances; some bundles straddle an instance's silhouette, so hits and misses mix.
TEST(InstancedScene, CoherentBundlesGetTheHitsOfSingleRays) {
    Device device;
    InstancedScene scene(device);
    addThreeInstances(scene);
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> uniform(-4, 4), aimJitter(-1.5f, 1.5f), spread(-0.02f, 0.02f);
    const std::array<Vec3f, 3>& centres = kThreeInstanceCentres;
    int hits = 0, misses = 0;
    for (int bundle = 0; bundle < 200; ++bundle) {
        const std::size_t count = 1 + bundle % InstancedScene::kMaxCoherentRays;
        const Vec3f origin{uniform(rng), uniform(rng), 8};
        const Vec3f aim = centres[bundle % 3] + Vec3f{aimJitter(rng), aimJitter(rng), 0};
        std::vector<Ray> rays;
        for (std::size_t i = 0; i < count; ++i)
            rays.push_back({origin, normalize(aim - origin) + Vec3f{spread(rng), spread(rng), spread(rng)}});
        std::vector<std::optional<Hit>> coherent(count);
        scene.intersectCoherent(rays, coherent);
        for (std::size_t i = 0; i < count; ++i) {
            const auto single = scene.intersect(rays[i], 0, std::numeric_limits<float>::infinity());
            ASSERT_EQ(coherent[i].has_value(), single.has_value()) << "bundle " << bundle << " ray " << i;
            if (!single) {
                ++misses;
                continue;
            }
            ++hits;
            EXPECT_EQ(coherent[i]->instance, single->instance);
            EXPECT_EQ(coherent[i]->primitive, single->primitive);
            EXPECT_NEAR(coherent[i]->t, single->t, 1e-5f * single->t);
            EXPECT_LT(length(coherent[i]->position - single->position), 1e-5f);
            EXPECT_EQ(coherent[i]->geometricNormal, single->geometricNormal);
        }
    }
    EXPECT_GT(hits, 1000);
    EXPECT_GT(misses, 1000);
    EXPECT_EQ(scene.invalidRayCount(), 0u);
}

TEST(InstancedScene, UntraceableRaysInABundleMissAloneAndAreCounted) {
    Device device;
    InstancedScene scene(device);
    scene.addInstance(scene.addPrototype(makeBox()), translation({}), "box");
    scene.commit();
    const float nan = std::nanf("");
    const std::vector<Ray> rays = {{{0, 0, 10}, kDown},   {{0, 0, 10}, {nan, 0, -1}}, {{0.1f, 0, 10}, kDown},
                                   {{nan, 0, 10}, kDown}, {{0, 0, 10}, kDown, 2.0f},  {{0, 0.1f, 10}, kDown}};
    std::vector<std::optional<Hit>> hits(rays.size());
    scene.intersectCoherent(rays, hits);
    EXPECT_TRUE(hits[0] && hits[2] && hits[5]);
    EXPECT_FALSE(hits[1] || hits[3] || hits[4]);  // NaN direction, NaN origin, time beyond 1
    EXPECT_FLOAT_EQ(hits[5]->t, 9.5f);
    EXPECT_EQ(scene.invalidRayCount(), 3u);
}

TEST(InstancedScene, CoherentBundlesOfTheWrongSizeAreErrors) {
    Device device;
    InstancedScene scene(device);
    scene.addInstance(scene.addPrototype(makeBox()), translation({}), "box");
    std::vector<Ray> rays(2, Ray{{0, 0, 10}, kDown});
    std::vector<std::optional<Hit>> hits(2);
    EXPECT_THROW(scene.intersectCoherent(rays, hits), Error);  // not committed
    scene.commit();
    std::vector<std::optional<Hit>> tooFew(1);
    EXPECT_THROW(scene.intersectCoherent(rays, tooFew), Error);
    const std::vector<Ray> tooMany(InstancedScene::kMaxCoherentRays + 1, Ray{{0, 0, 10}, kDown});
    std::vector<std::optional<Hit>> room(tooMany.size());
    EXPECT_THROW(scene.intersectCoherent(tooMany, room), Error);
    scene.intersectCoherent(std::span<const Ray>(), std::span<std::optional<Hit>>());  // nothing to do
}

TEST(InstancedScene, BoundsCoverTheInstances) {
    Device device;
    InstancedScene scene(device);
    const PrototypeId box = scene.addPrototype(makeBox());
    scene.addInstance(box, translation({10, 0, 0}), "a");
    scene.addInstance(box, scaleThenTranslate({2, 2, 2}, {0, -5, 0}), "b");
    scene.commit();
    const Bounds3f b = scene.bounds();
    EXPECT_LE(b.lower.x, -1.0f);
    EXPECT_GE(b.upper.x, 10.5f);
    EXPECT_LE(b.lower.y, -6.0f);
    EXPECT_GE(b.upper.y, 0.5f);
    EXPECT_LT(b.upper.x, 10.6f);
}

TEST(InstancedScene, UnknownIdsAreErrors) {
    Device device;
    InstancedScene scene(device);
    EXPECT_THROW(scene.addInstance(PrototypeId{3}, translation({}), "ghost"), Error);
    EXPECT_THROW(scene.setInstanceTransform(InstanceId{0}, translation({})), Error);
    EXPECT_THROW(scene.prototypeMesh(PrototypeId{0}), Error);
}

TEST(InstancedScene, InvalidMeshIsAnErrorNamingIt) {
    Device device;
    InstancedScene scene(device);
    TriangleMesh mesh = makeBox();
    mesh.name = "broken.obj";
    mesh.triangles[3][1] = 99;
    try {
        scene.addPrototype(mesh);
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("mesh \"broken.obj\": triangle 3 uses vertex 99"), std::string::npos);
    }
    EXPECT_EQ(scene.prototypeCount(), 0u);
    EXPECT_EQ(scene.prototypeBuildCount(), 0u);
}

}  // namespace
}  // namespace versor
