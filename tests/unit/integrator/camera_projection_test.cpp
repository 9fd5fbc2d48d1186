// Camera::rasterPosition, the projection the motion AOV uses: the inverse of generateRay through
// the centre of projection, for perspective and orthographic cameras, and nothing for a point
// that is not in front.
#include <gtest/gtest.h>

#include <optional>

#include "renderer/integrator/camera.h"

namespace versor {
namespace {

const Mat4 kPose = Camera::lookAt({1, 2, 3}, {-2, 0.5, -1}, {0, 1, 0});

// The point `distance` along the ray `camera` generates through raster position `raster`.
Vec3 pointSeenAt(const Camera& camera, const Vec2& raster, double distance) {
    const CameraRay ray = camera.generateRay(raster, {0.5f, 0.5f});
    return Vec3(ray.origin) + Vec3(ray.direction) * distance;
}

TEST(CameraProjection, IsTheInverseOfGenerateRayForPerspectiveAndOrthographicCameras) {
    const Camera perspective(kPose, 40.0, 320, 200);
    const Camera orthographic(kPose, 40.0, 320, 200, {}, 5.0);
    for (const Camera* camera : {&perspective, &orthographic})
        for (const Vec2 raster : {Vec2{0.0, 0.0}, Vec2{160.0, 100.0}, Vec2{37.25, 181.5}, Vec2{320.0, 3.0}})
            for (const double distance : {0.5, 7.0, 120.0}) {
                const std::optional<Vec2> projected = camera->rasterPosition(pointSeenAt(*camera, raster, distance));
                ASSERT_TRUE(projected);
                // The ray's direction is rounded to float: a few 1e-7 of the image's width.
                EXPECT_NEAR(projected->x, raster.x, 1e-4) << raster.x << ", " << raster.y << " at " << distance;
                EXPECT_NEAR(projected->y, raster.y, 1e-4) << raster.x << ", " << raster.y << " at " << distance;
            }
}

TEST(CameraProjection, APointNotInFrontHasNoRasterPosition) {
    const Camera perspective(Mat4::identity(), 40.0, 32, 32);
    EXPECT_FALSE(perspective.rasterPosition({0.1, 0.2, 1.0}));  // behind
    EXPECT_FALSE(perspective.rasterPosition({0.1, 0.2, 0.0}));  // in the camera's plane
    EXPECT_TRUE(perspective.rasterPosition({0.1, 0.2, -1e-3}));
    const Camera orthographic(Mat4::identity(), 40.0, 32, 32, {}, 2.0);
    EXPECT_FALSE(orthographic.rasterPosition({0.1, 0.2, 1e-3}));
    // On the image plane, where its rays start: the corner of the image.
    const std::optional<Vec2> corner = orthographic.rasterPosition({-1.0, 1.0, 0.0});
    ASSERT_TRUE(corner);
    EXPECT_EQ(corner->x, 0.0);
    EXPECT_EQ(corner->y, 0.0);
}

}  // namespace
}  // namespace versor
