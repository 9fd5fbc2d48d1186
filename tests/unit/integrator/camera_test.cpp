#include "renderer/integrator/camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "renderer/core/error.h"
#include "tests/unit/core/expect_error.h"

namespace versor {
namespace {

constexpr double kDegrees = std::numbers::pi / 180.0;

double angleBetween(const Vec3f& a, const Vec3& b) {
    return std::acos(std::clamp(dot(Vec3(a), b) / (length(Vec3(a)) * length(b)), -1.0, 1.0));
}

using test::expectErrorContaining;

Camera makeCamera(ThinLens lens = {}) {
    return Camera(Camera::lookAt({1, 2, 3}, {-2, 0.5, -1}, {0, 1, 0}), 40.0, 320, 200, lens);
}

TEST(Camera, OrthographicRaysAreParallelFromAnImageOfTheGivenHeight) {
    const Mat4 pose = Camera::lookAt({1, 2, 3}, {-2, 0.5, -1}, {0, 1, 0});
    const Camera camera(pose, 40.0, 320, 200, {}, 5.0);
    EXPECT_TRUE(camera.isOrthographic());
    EXPECT_EQ(camera.pixelSpreadAngle(), 0.0);
    EXPECT_DOUBLE_EQ(camera.pixelWidthAtCamera(), 5.0 / 200);
    const CameraRay centre = camera.generateRay({160.0, 100.0}, {0.3f, 0.7f});
    const CameraRay corner = camera.generateRay({0.0, 0.0}, {0.9f, 0.1f});
    for (const CameraRay& ray : {centre, corner}) {
        EXPECT_LT(angleBetween(ray.direction, camera.forward()), 1e-6);
        EXPECT_EQ(ray.depthPerUnitDistance, 1.0f);
    }
    EXPECT_LT(length(Vec3(centre.origin) - Vec3{1, 2, 3}), 1e-6);
    // The top-left corner starts half the image's width left and half its height up, in the
    // camera's own right and up directions.
    const Vec3 right = pose.linear().column(0), up = pose.linear().column(1);
    const Vec3 offset = Vec3(corner.origin) - Vec3{1, 2, 3};
    EXPECT_NEAR(dot(offset, right), -2.5 * 320 / 200, 1e-5);
    EXPECT_NEAR(dot(offset, up), 2.5, 1e-5);
    expectErrorContaining([&] { Camera(pose, 40.0, 32, 20, {0.1, 1.0}, 5.0); }, "has no lens");
    expectErrorContaining([&] { Camera(pose, 40.0, 32, 20, {}, -1.0); }, "orthographic height");
}

TEST(Camera, CentrePixelLooksAlongTheCameraAxis) {
    const Camera camera = makeCamera();
    const CameraRay ray = camera.generateRay({160.0, 100.0}, {0.3f, 0.7f});
    EXPECT_LT(angleBetween(ray.direction, camera.forward()), 1e-6);
    EXPECT_NEAR(length(ray.direction), 1.0f, 1e-6f);
    EXPECT_NEAR(ray.depthPerUnitDistance, 1.0f, 1e-6f);
}

TEST(Camera, EdgeAndCornerRaysMakeTheHalfFovAngles) {
    const Camera camera = makeCamera();
    const Mat3 axes = camera.worldFromCamera().linear();
    const Vec3 right = axes.column(0), up = axes.column(1);
    const double tanY = std::tan(20.0 * kDegrees), tanX = tanY * 320.0 / 200.0;

    const CameraRay top = camera.generateRay({160.0, 0.0}, {});
    EXPECT_NEAR(angleBetween(top.direction, camera.forward()), 20.0 * kDegrees, 1e-6);
    EXPECT_GT(dot(Vec3(top.direction), up), 0.0);  // raster y = 0 is the top of the image

    const CameraRay left = camera.generateRay({0.0, 100.0}, {});
    EXPECT_NEAR(angleBetween(left.direction, camera.forward()), std::atan(tanX), 1e-6);
    EXPECT_LT(dot(Vec3(left.direction), right), 0.0);

    const CameraRay topLeft = camera.generateRay({0.0, 0.0}, {});
    EXPECT_NEAR(angleBetween(topLeft.direction, camera.forward()), std::atan(std::hypot(tanX, tanY)), 1e-6);
    const CameraRay bottomRight = camera.generateRay({320.0, 200.0}, {});
    EXPECT_NEAR(angleBetween(bottomRight.direction, -Vec3(topLeft.direction)),
                std::numbers::pi - 2.0 * std::atan(std::hypot(tanX, tanY)), 1e-6);
    EXPECT_GT(dot(Vec3(bottomRight.direction), right), 0.0);
    EXPECT_LT(dot(Vec3(bottomRight.direction), up), 0.0);
}

TEST(Camera, LookAtCameraSeesTheTargetAtTheCentre) {
    const Vec3 position{4, -1, 2.5}, target{-3, 2, 7};
    const Camera camera(Camera::lookAt(position, target, {0, 1, 0}), 60.0, 64, 48);
    const CameraRay ray = camera.generateRay({32.0, 24.0}, {});
    const Vec3 toTarget = target - Vec3(ray.origin);
    const double t = dot(toTarget, Vec3(ray.direction));
    EXPECT_GT(t, 0.0);
    EXPECT_LT(length(Vec3(ray.origin) + Vec3(ray.direction) * t - target), 1e-5);
    EXPECT_NEAR(camera.depth(target), length(target - position), 1e-9);
}

TEST(Camera, LookAtIsARightHandedRotationWithUpInTheImagePlane) {
    const Mat4 m = Camera::lookAt({0, 0, 0}, {1, 0.2, -3}, {0.1, 1, 0});
    const Mat3 r = m.linear();
    EXPECT_NEAR(determinant(r), 1.0, 1e-12);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) EXPECT_NEAR(dot(r.column(i), r.column(j)), i == j ? 1.0 : 0.0, 1e-12);
    EXPECT_LT(length(-r.column(2) - normalize(Vec3{1, 0.2, -3})), 1e-12);
    EXPECT_GT(dot(r.column(1), Vec3{0.1, 1, 0}), 0.0);
    // The default glTF camera: at the origin looking down -z with +y up is the identity.
    const Mat4 identity = Camera::lookAt({0, 0, 0}, {0, 0, -1}, {0, 1, 0});
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) EXPECT_EQ(identity(i, j), i == j ? 1.0 : 0.0);
}

TEST(Camera, ThinLensRaysAllPassThroughTheFocusPlanePoint) {
    const ThinLens lens{0.25, 6.0};
    const Camera camera = makeCamera(lens);
    const Camera pinhole = makeCamera();
    std::mt19937 rng(42);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (const Vec2 raster : {Vec2{160.0, 100.0}, Vec2{3.5, 190.25}, Vec2{300.0, 10.0}}) {
        const CameraRay chief = pinhole.generateRay(raster, {});
        const Vec3 focusPoint =
            Vec3(chief.origin) + Vec3(chief.direction) * (lens.focusDistance / chief.depthPerUnitDistance);
        double maxOffset = 0.0;
        for (int i = 0; i < 64; ++i) {
            const CameraRay ray = camera.generateRay(raster, {u(rng), u(rng)});
            const Vec3 offset = Vec3(ray.origin) - camera.position();
            maxOffset = std::max(maxOffset, length(offset));
            EXPECT_LE(length(offset), lens.apertureRadius * (1.0 + 1e-6));
            EXPECT_NEAR(dot(offset, camera.forward()), 0.0, 1e-6);  // origins lie on the lens plane
            const Vec3 hit = Vec3(ray.origin) + Vec3(ray.direction) * (lens.focusDistance / ray.depthPerUnitDistance);
            EXPECT_LT(length(hit - focusPoint), 2e-5) << "raster " << raster.x << ", " << raster.y;
        }
        EXPECT_GT(maxOffset, 0.5 * lens.apertureRadius);  // the lens really was sampled
    }
}

TEST(Camera, PinholeRaysShareTheOrigin) {
    const Camera camera = makeCamera();
    const Vec3f origin(camera.position());
    for (const Vec2 raster : {Vec2{0.0, 0.0}, Vec2{320.0, 200.0}, Vec2{17.25, 150.5}})
        for (const Vec2f lens : {Vec2f{0.0f, 0.0f}, Vec2f{0.99f, 0.1f}})
            EXPECT_EQ(camera.generateRay(raster, lens).origin, origin);
}

TEST(Camera, DepthIsPlanarDistanceAlongTheViewAxis) {
    const Camera camera = makeCamera({0.1, 3.0});
    const CameraRay ray = camera.generateRay({20.0, 180.0}, {0.8f, 0.3f});
    EXPECT_LT(ray.depthPerUnitDistance, 0.95f);  // off-axis rays gain depth slower than distance
    for (double t : {0.5, 4.0, 100.0}) {
        const Vec3 p = Vec3(ray.origin) + Vec3(ray.direction) * t;
        EXPECT_NEAR(camera.depth(p), t * ray.depthPerUnitDistance, 1e-5 * t);
    }
    EXPECT_LT(camera.depth(camera.position() - camera.forward()), 0.0);  // behind the camera
}

TEST(Camera, LookAtRejectsDegenerateInputs) {
    expectErrorContaining([] { Camera::lookAt({1, 2, 3}, {1, 2, 3}, {0, 1, 0}); }, "same point");
    expectErrorContaining([] { Camera::lookAt({0, 0, 0}, {0, 5, 0}, {0, 1, 0}); }, "parallel");
    expectErrorContaining([] { Camera::lookAt({0, 0, 0}, {0, -5, 0}, {0, 2, 0}); }, "parallel");
    expectErrorContaining([] { Camera::lookAt({0, 0, 0}, {0, 0, -1}, {0, 0, 0}); }, "zero vector");
    expectErrorContaining([] { Camera::lookAt({0, 0, NAN}, {0, 0, -1}, {0, 1, 0}); }, "finite");
    EXPECT_NO_THROW(Camera::lookAt({0, 0, 0}, {0, 5, 0.01}, {0, 1, 0}));  // steep, but not parallel
}

TEST(Camera, RejectsTransformsThatAreNotRigidAndBadParameters) {
    Mat4 scaled = Mat4::identity();
    scaled(0, 0) = 2.0;
    expectErrorContaining([&] { Camera(scaled, 45.0, 8, 8); }, "column 0");
    Mat4 sheared = Mat4::identity();
    sheared(0, 1) = 0.6;  // column 1 stays unit length but leans towards column 0
    sheared(1, 1) = 0.8;
    expectErrorContaining([&] { Camera(sheared, 45.0, 8, 8); }, "shear");
    Mat4 mirrored = Mat4::identity();
    mirrored(2, 2) = -1.0;
    expectErrorContaining([&] { Camera(mirrored, 45.0, 8, 8); }, "mirror");
    Mat4 projective = Mat4::identity();
    projective(3, 2) = 1.0;
    expectErrorContaining([&] { Camera(projective, 45.0, 8, 8); }, "bottom row");
    const Mat4 id = Mat4::identity();
    expectErrorContaining([&] { Camera(id, 180.0, 8, 8); }, "field of view");
    expectErrorContaining([&] { Camera(id, 0.0, 8, 8); }, "field of view");
    expectErrorContaining([&] { Camera(id, 45.0, 0, 8); }, "image size");
    expectErrorContaining([&] { Camera(id, 45.0, 8, 8, {-0.1, 1.0}); }, "aperture");
    expectErrorContaining([&] { Camera(id, 45.0, 8, 8, {0.1, 0.0}); }, "focus distance");
    EXPECT_NO_THROW(Camera(id, 45.0, 8, 8, {0.0, 0.0}));  // a pinhole ignores the focus distance
}

TEST(Camera, PixelSpreadAngleIsTheAngleOfOnePixelAtTheCentre) {
    // 90 degrees over 100 rows: the image plane at z = -1 is 2 high, a pixel 0.02.
    const Camera camera(Mat4::identity(), 90.0, 50, 100);
    EXPECT_DOUBLE_EQ(camera.pixelSpreadAngle(), std::atan(0.02));
}

}  // namespace
}  // namespace versor
