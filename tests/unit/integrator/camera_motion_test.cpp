// A camera moving over the shutter: rays at a time come from the pose interpolated between the
// neighbouring steps (slerp of the rotation, lerp of the position), the header pose is the
// shutter centre's, and steps that are not rigid are refused.
#include "renderer/integrator/camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "renderer/core/error.h"
#include "renderer/math/quaternion_interpolation.h"
#include "tests/unit/core/expect_error.h"

namespace versor {
namespace {

using test::expectErrorContaining;

TrsTransform pose(const Vec3& position, const Vec3& axis, double degrees) {
    return {position, quaternionFromAxisAngleDegrees(axis, degrees), {1, 1, 1}};
}

// A dolly with a pan: three steps 12 degrees apart about a tilted axis.
std::vector<TrsTransform> panningSteps() {
    return {pose({0, 1, 5}, {0.2, 1, 0}, 0), pose({0.6, 1.1, 4.8}, {0.2, 1, 0}, 12),
            pose({1.4, 1.0, 4.4}, {0.2, 1, 0}, 24)};
}

Camera stillCamera(const TrsTransform& t, ThinLens lens = {}) { return Camera(toMatrix(t), 50.0, 64, 48, lens); }

Camera movingCamera(ThinLens lens = {}) {
    Camera camera = stillCamera(panningSteps()[0], lens);
    camera.setMotion(panningSteps());
    return camera;
}

void expectRaysNear(const CameraRay& a, const CameraRay& b, float tolerance, const std::string& what) {
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(a.origin[c], b.origin[c], tolerance) << what;
        EXPECT_NEAR(a.direction[c], b.direction[c], tolerance) << what;
    }
    EXPECT_EQ(a.depthPerUnitDistance, b.depthPerUnitDistance) << what;
}

const Vec2 kRasters[] = {{0.0, 0.0}, {32.0, 24.0}, {63.5, 3.25}, {10.0, 47.9}};

TEST(CameraMotion, RaysAtTheStepTimesComeFromTheSteps) {
    const ThinLens lens{0.05, 3.0};
    const Camera camera = movingCamera(lens);
    const std::vector<TrsTransform> steps = panningSteps();
    for (std::size_t k = 0; k < steps.size(); ++k) {
        const Camera still = stillCamera(steps[k], lens);
        const float time = float(k) / 2.0f;
        for (const Vec2& raster : kRasters)
            expectRaysNear(camera.generateRay(raster, {0.3f, 0.8f}, time), still.generateRay(raster, {0.3f, 0.8f}),
                           1e-6f, "step " + std::to_string(k));
    }
}

TEST(CameraMotion, InBetweenTimesSlerpTheRotationAndLerpThePosition) {
    const Camera camera = movingCamera();
    const std::vector<TrsTransform> steps = panningSteps();
    for (const double time : {0.1, 0.3, 0.5, 0.55, 0.8, 0.99}) {
        // Segment and fraction as Embree takes them for instances: two segments over [0, 1].
        const std::size_t segment = time < 0.5 ? 0 : 1;
        const double f = time * 2.0 - double(segment);
        const TrsTransform& a = steps[segment];
        const TrsTransform& b = steps[segment + 1];
        const TrsTransform expected{
            (1 - f) * a.translation + f * b.translation, slerp(a.rotation, b.rotation, f), {1, 1, 1}};
        const Camera still = stillCamera(expected);
        for (const Vec2& raster : kRasters)
            expectRaysNear(camera.generateRay(raster, {}, float(time)), still.generateRay(raster, {}), 1e-6f,
                           "time " + std::to_string(time));
    }
}

TEST(CameraMotion, WorldFromCameraIsTheShutterCentre) {
    const Camera camera = movingCamera();
    EXPECT_TRUE(camera.isMoving());
    const Mat4 centre = toMatrix(panningSteps()[1]);  // three steps: the middle one is at 0.5
    for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 4; ++col) EXPECT_NEAR(camera.worldFromCamera().m[row][col], centre.m[row][col], 1e-12);
    EXPECT_NEAR(camera.position().x, 0.6, 1e-12);
    EXPECT_EQ(camera.worldFromCameraAt(0.5f), camera.worldFromCamera());
}

TEST(CameraMotion, TimesOutsideTheShutterAreClamped) {
    const Camera camera = movingCamera();
    const Vec2 raster{20, 30};
    EXPECT_EQ(camera.generateRay(raster, {}, 2.0f).direction, camera.generateRay(raster, {}, 1.0f).direction);
    EXPECT_EQ(camera.generateRay(raster, {}, -1.0f).origin, camera.generateRay(raster, {}, 0.0f).origin);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    EXPECT_EQ(camera.generateRay(raster, {}, nan).direction, camera.generateRay(raster, {}, 0.0f).direction);
}

TEST(CameraMotion, StillCameraIgnoresTheTime) {
    const Camera camera = stillCamera(panningSteps()[1], {0.1, 2.0});
    EXPECT_FALSE(camera.isMoving());
    for (const Vec2& raster : kRasters) {
        const CameraRay a = camera.generateRay(raster, {0.6f, 0.1f});
        const CameraRay b = camera.generateRay(raster, {0.6f, 0.1f}, 0.7f);
        EXPECT_EQ(a.origin, b.origin);
        EXPECT_EQ(a.direction, b.direction);
    }
    EXPECT_EQ(camera.worldFromCameraAt(0.3f), camera.worldFromCamera());
}

TEST(CameraMotion, StepsThatAreNotRigidAreErrorsNamingTheStep) {
    Camera camera = stillCamera(panningSteps()[0]);
    std::vector<TrsTransform> steps = panningSteps();
    steps[1].scale = {2, 1, 1};
    expectErrorContaining([&] { camera.setMotion(steps); }, "camera: motion step 1 of 3 must be a rotation");
    steps = panningSteps();
    steps[2].scale = {1, 1, -1};
    expectErrorContaining([&] { camera.setMotion(steps); },
                          "motion step 2 of 3 must be a rotation and translation "
                          "only, but its linear part is a mirror");
    steps = panningSteps();
    steps[0].rotation = {0, 0, 0, 0};
    expectErrorContaining([&] { camera.setMotion(steps); }, "camera: motion step 0 of 3: rotation");
    steps = panningSteps();
    steps[1].translation.y = std::numeric_limits<double>::quiet_NaN();
    expectErrorContaining([&] { camera.setMotion(steps); }, "non-finite");
    expectErrorContaining([&] { camera.setMotion(std::vector<TrsTransform>(1)); }, "2 to 129 time steps, found 1");
    EXPECT_FALSE(camera.isMoving()) << "a refused motion leaves the camera as it was";
    EXPECT_EQ(camera.worldFromCamera(), toMatrix(panningSteps()[0]));
}

TEST(CameraMotion, UnnormalizedAndFlippedRotationsTakeTheShortArc) {
    Camera camera = stillCamera(pose({0, 0, 0}, {0, 1, 0}, 0));
    // The second key as -3 q: the same rotation, not unit, on the other hemisphere.
    const Quaternion q1 = quaternionFromAxisAngleDegrees({0, 1, 0}, 20);
    camera.setMotion(std::vector<TrsTransform>{pose({0, 0, 0}, {0, 1, 0}, 0), {{0, 0, 0}, -3.0 * q1, {1, 1, 1}}});
    // Halfway the camera has turned 10 degrees about y, not 170 the other way.
    EXPECT_NEAR(camera.forward().x, -std::sin(10 * std::numbers::pi / 180), 1e-12);
    EXPECT_NEAR(camera.forward().z, -std::cos(10 * std::numbers::pi / 180), 1e-12);
}

}  // namespace
}  // namespace versor
