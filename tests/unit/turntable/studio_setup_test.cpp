#include <gtest/gtest.h>

#include <cmath>

#include "renderer/math/rotation_matrix.h"
#include "renderer/scene/scene_loader.h"
#include "renderer/turntable/studio_setup.h"
#include "renderer/turntable/turntable_framing.h"
#include "tests/unit/turntable/turntable_test_support.h"

namespace versor {
namespace {

TurntableFraming framingFor(double size, double elevation, int width = 320, int height = 240) {
    const ModelBounds box{size * Vec3{-1, -0.5, -0.25}, size * Vec3{1, 0.5, 0.25}};
    return frameTurntable(test::boxRequest(box, {0, 1, 0}, elevation, 30, width, height));
}

TEST(StudioSetup, LightsFaceThePivotWithHorizontalSides) {
    for (const StudioLight& light : studioSetup(framingFor(1, 20)).lights) {
        SCOPED_TRACE(light.name);
        const Vec3 front = rotate(light.rotation, Vec3{0, 1, 0});
        EXPECT_NEAR(dot(front, normalize(-light.position)), 1.0, 1e-12);
        EXPECT_NEAR(rotate(light.rotation, Vec3{1, 0, 0}).y, 0.0, 1e-12);
    }
    const Quaternion down = aimRectangle({0, -1, 0});
    EXPECT_NEAR(rotate(down, Vec3{0, 1, 0}).y, -1.0, 1e-12);
}

TEST(StudioSetup, ExposureDoesNotDependOnTheModelsSize) {
    const StudioSetup small = studioSetup(framingFor(1e-3, 20));
    const StudioSetup large = studioSetup(framingFor(1e3, 20));
    ASSERT_EQ(small.lights.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(small.lights[i].radiance, large.lights[i].radiance);
        EXPECT_NEAR(large.lights[i].position.x, 1e6 * small.lights[i].position.x,
                    1e-9 * std::abs(large.lights[i].position.x));
        EXPECT_NEAR(large.lights[i].width, 1e6 * small.lights[i].width, 1e-9 * large.lights[i].width);
    }
    EXPECT_NEAR(large.groundRadius, 1e6 * small.groundRadius, 1e-9 * large.groundRadius);
    // The key gives 3 W/m^2 at the pivot: L A / D^2.
    const StudioLight& key = small.lights[0];
    EXPECT_NEAR(key.radiance.x * key.width * key.depth / lengthSquared(key.position), 3.0, 1e-5);
}

// A studio light seen by the camera would burn a white patch into every frame.
TEST(StudioSetup, LightsStayOutOfTheFrame) {
    for (double elevation : {0.0, 20.0, 45.0, 70.0})
        for (const auto& [w, h] : {std::pair{320, 240}, {1280, 540}, {240, 320}}) {
            const TurntableFraming framing = framingFor(1, elevation, w, h);
            Scene scene;  // only the camera and the film size matter to test::project
            scene.camera.worldFromCamera = AnimatedTransform::constant(TrsTransform{
                framing.cameraPosition,
                quaternionFromMatrix(Camera::lookAt(framing.cameraPosition, framing.lookAt, framing.up).linear())});
            scene.camera.verticalFovDegrees = framing.verticalFovDegrees;
            scene.output.width = w;
            scene.output.height = h;
            for (const StudioLight& light : studioSetup(framing).lights) {
                for (int i = 0; i < 5; ++i) {
                    const Vec3 local = i == 4 ? Vec3{} : Vec3{(i & 1) ? 0.5 : -0.5, 0, (i & 2) ? 0.5 : -0.5};
                    const Vec3 world =
                        light.position + rotate(light.rotation, hadamard(local, Vec3{light.width, 1, light.depth}));
                    EXPECT_FALSE(test::project(scene, 1, world).inside())
                        << light.name << " point " << i << " is in the frame at elevation " << elevation << ", " << w
                        << "x" << h;
                }
            }
        }
}

}  // namespace
}  // namespace versor
