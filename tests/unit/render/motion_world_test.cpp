// RenderWorld's per-frame placement: sharp transforms, hidden objects, motion steps, and the
// lights a placement gives (moving emitters left to BSDF sampling, mirrored emitters facing the
// way their hits say).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "renderer/core/error.h"
#include "tests/unit/core/expect_error.h"
#include "tests/unit/render/render_test_support.h"

namespace versor {
namespace {

using test::expectErrorContaining;

TrsTransform at(const Vec3& t, const Vec3& s = {1, 1, 1}) { return {t, Quaternion::identity(), s}; }

// A box ("crate", object 0) and a one-sided lamp ("lamp", object 1) facing down, over nothing.
Scene crateAndLamp() {
    return test::sceneFromJson(R"({
      "camera": {"position": [0, 1, 6], "look_at": [0, 0, 0]},
      "film": {"resolution": [8, 8], "spp": 1},
      "materials": {"white": {"type": "diffuse"}, "lamp": {"type": "emissive", "radiance": [5, 5, 5]}},
      "objects": [{"name": "crate", "shape": "box", "material": "white"},
                  {"name": "lamp", "shape": "rectangle", "material": "lamp", "translation": [0, 3, 0],
                   "rotation": [1, 0, 0, 0]}]
    })");
}

const Ray kDownOntoCrate{{0, 5, 0.1f}, {0, -1, 0}};

TEST(MotionWorld, ZeroScaleHidesAnObjectForTheFrame) {
    const Scene scene = crateAndLamp();
    RenderWorld world(scene);
    const TrsTransform lamp{{0, 3, 0}, Quaternion(1, 0, 0, 0), {1, 1, 1}};
    // The lamp's hits would hide the crate from above: move the lamp aside first.
    const TrsTransform lampAside{{5, 3, 0}, Quaternion(1, 0, 0, 0), {1, 1, 1}};
    world.setObjectTransforms(std::vector<TrsTransform>{at({0, 0, 0}, {1, 0, 1}), lampAside});
    EXPECT_FALSE(world.geometry().isVisible(InstanceId{0}));
    EXPECT_FALSE(world.geometry().intersect(kDownOntoCrate, 0, 10));
    world.setObjectTransforms(std::vector<TrsTransform>{at({0, 0, 0}), lamp});
    EXPECT_TRUE(world.geometry().isVisible(InstanceId{0}));
    // The crate is back, under the lamp (hit first from above).
    const auto hit = world.geometry().intersect({{0.1f, 1, 0.1f}, {0, -1, 0}}, 0, 10);
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->instance, InstanceId{0});
    EXPECT_FLOAT_EQ(hit->t, 0.5f);
    // A hidden emitter gives no light.
    world.setObjectTransforms(std::vector<TrsTransform>{at({0, 0, 0}), at({0, 3, 0}, {0, 0, 0})});
    EXPECT_TRUE(world.gatherLights().triangles.empty());
}

TEST(MotionWorld, SharpPlacementNeedsOneTransformPerObject) {
    const Scene scene = crateAndLamp();
    RenderWorld world(scene);
    expectErrorContaining(
        [&] {
            world.setObjectTransforms(std::vector<TrsTransform>{at({0, 0, 0})});
        },
        "expected 2 transforms, one per object, found 1");
    TrsTransform far = at({0, 0, 0});
    far.translation.x = std::numeric_limits<double>::infinity();
    expectErrorContaining(
        [&] {
            world.setObjectTransforms(std::vector<TrsTransform>{far, at({0, 3, 0})});
        },
        "instance \"crate\"");
}

// The object's name is formatted only for a rotation that fails (placing formats no names), and
// then the error still names it, sharp or through equal (still) motion steps.
TEST(MotionWorld, RotationThatCannotBeNormalizedIsAnErrorNamingTheObject) {
    const Scene scene = crateAndLamp();
    RenderWorld world(scene);
    TrsTransform notANumber = at({0, 3, 0});
    notANumber.rotation.x = std::numeric_limits<double>::quiet_NaN();
    expectErrorContaining(
        [&] {
            world.setObjectTransforms(std::vector<TrsTransform>{at({0, 0, 0}), notANumber});
        },
        "object \"lamp\": rotation");
    TrsTransform zero = at({0, 0, 0});
    zero.rotation = Quaternion(0, 0, 0, 0);
    expectErrorContaining(
        [&] {
            world.setObjectMotion(0, std::vector<TrsTransform>{zero, zero});
        },
        "object \"crate\": rotation");
    // A rotation far from unit length is fine: normalized, not refused.
    TrsTransform tiny = at({0, 0, 0});
    tiny.rotation = Quaternion(0, 0, 0, 1e-200);
    world.setObjectTransforms(std::vector<TrsTransform>{tiny, at({0, 3, 0})});
    EXPECT_TRUE(world.geometry().worldFromObject(InstanceId{0}) == Mat4::identity());
}

TEST(MotionWorld, MovingObjectsAndEqualStepsSharp) {
    const Scene scene = crateAndLamp();
    RenderWorld world(scene);
    EXPECT_FALSE(world.hasMotion());
    world.setObjectMotion(0, std::vector<TrsTransform>{at({1, 0, 0}), at({1, 0, 0})});
    world.commit();
    EXPECT_FALSE(world.geometry().isMoving(InstanceId{0})) << "a still object gets no motion steps";
    EXPECT_FALSE(world.hasMotion());
    EXPECT_EQ(world.geometry().worldFromObject(InstanceId{0}), toMatrix(at({1, 0, 0})));

    world.setObjectMotion(0, std::vector<TrsTransform>{at({-2, 0, 0}), at({0, 0, 0}), at({2, 0, 0})});
    EXPECT_THROW(world.geometry().intersect(kDownOntoCrate, 0, 10), Error) << "motion waits for commit()";
    world.commit();
    EXPECT_TRUE(world.hasMotion());
    // Under the lamp, from above: the crate passes below the ray in the middle of the shutter.
    const Vec3f origin{0, 1, 0.1f}, down{0, -1, 0};
    EXPECT_FALSE(world.geometry().intersect({origin, down, 0.0f}, 0, 10));
    const auto hit = world.geometry().intersect({origin, down, 0.5f}, 0, 10);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->t, 0.5f, 1e-6f);
    EXPECT_FALSE(world.geometry().intersect({origin, down, 1.0f}, 0, 10));
    // A sharp placement of every object ends the motion.
    world.setObjectTransforms(std::vector<TrsTransform>{at({0, 0, 0}), at({5, 3, 0})});
    EXPECT_FALSE(world.hasMotion());
    expectErrorContaining(
        [&] {
            world.setObjectMotion(2, std::vector<TrsTransform>{at({}), at({})});
        },
        "no object 2 (the scene has 2)");
    expectErrorContaining([&] { world.setObjectMotion(0, std::vector<TrsTransform>{}); },
                          "object \"crate\": motion needs 2 to 129 time steps, found 0");
}

TEST(MotionWorld, ZeroScaleInSomeStepsStandsInAsAMillionthAndInAllHides) {
    const Scene scene = crateAndLamp();
    RenderWorld world(scene);
    // Shrinking to nothing at shutter close, while turning.
    const TrsTransform open{{0, 0, 0}, quaternionFromAxisAngleDegrees({0, 1, 0}, 0), {2, 1, 1}};
    const TrsTransform close{{0, 0, 0}, quaternionFromAxisAngleDegrees({0, 1, 0}, 10), {0, 0, 0}};
    world.setObjectMotion(0, std::vector<TrsTransform>{open, close});
    world.commit();
    const std::span<const TrsTransform> steps = world.geometry().motionSteps(InstanceId{0});
    ASSERT_EQ(steps.size(), 2u);
    EXPECT_EQ(steps[1].scale, Vec3(2e-6, 1e-6, 1e-6));
    EXPECT_TRUE(world.geometry().isVisible(InstanceId{0}));
    // A negative scale keeps its sign in the stand-in (no sign change to refuse).
    world.setObjectMotion(0, std::vector<TrsTransform>{at({}, {0, 1, 1}), at({}, {-1, 1, 1})});
    EXPECT_EQ(world.geometry().motionSteps(InstanceId{0})[0].scale.x, -1e-6);
    // Flat in y for the whole shutter: nothing to trace.
    world.setObjectMotion(0, std::vector<TrsTransform>{at({}, {1, 0, 1}), at({1, 0, 0}, {2, 0, 1})});
    world.commit();
    EXPECT_FALSE(world.geometry().isVisible(InstanceId{0}));
    EXPECT_FALSE(world.hasMotion());
}

TEST(MotionWorld, ScaleChangingSignDuringTheShutterIsAnErrorNamingTheObject) {
    const Scene scene = crateAndLamp();
    RenderWorld world(scene);
    expectErrorContaining(
        [&] {
            world.setObjectMotion(0, std::vector<TrsTransform>{at({}, {1, 1, 1}), at({}, {1, 1, -1})});
        },
        "instance \"crate\", motion step 1 of 2: scale z changes sign");
}

TEST(MotionWorld, MovingEmittersAreLeftToBsdfSampling) {
    const Scene scene = crateAndLamp();
    RenderWorld world(scene);
    ASSERT_EQ(world.gatherLights().triangles.size(), 2u);
    const TrsTransform lamp{{0, 3, 0}, Quaternion(1, 0, 0, 0), {1, 1, 1}};
    TrsTransform lampLater = lamp;
    lampLater.translation.x = 1;
    world.setObjectMotion(1, std::vector<TrsTransform>{lamp, lampLater});
    world.commit();
    const LightSet lights = world.gatherLights();
    EXPECT_TRUE(lights.triangles.empty());
    // The scene radius still covers the lamp's whole slide (Embree's motion bounds): the crate
    // [-0.5, 0.5]^3 and the lamp from x in [-0.5, 0.5] to [0.5, 1.5] at y = 3 span 2 x 3.5 x 1.
    EXPECT_GE(lights.sceneRadius, 0.5f * std::sqrt(2.0f * 2.0f + 3.5f * 3.5f + 1.0f) - 1e-4f);
    // Still again: a light again.
    world.setObjectMotion(1, std::vector<TrsTransform>{lampLater, lampLater});
    world.commit();
    const LightSet still = world.gatherLights();
    ASSERT_EQ(still.triangles.size(), 2u);
    for (const EmissiveTriangle& e : still.triangles) EXPECT_NEAR(std::min({e.p0.x, e.p1.x, e.p2.x}), 0.5f, 1e-6f);
}

TEST(MotionWorld, MirroredEmitterEmitsFromTheSideItsHitsCallFront) {
    const Scene scene = crateAndLamp();
    RenderWorld world(scene);
    // Scale y = -1 mirrors the lamp (a flat square at y = 0 in object space) to face down
    // without turning it: the same square as the scene's 180-degree turn about x.
    world.setObjectTransforms(std::vector<TrsTransform>{at({5, 0, 0}), at({0, 3, 0}, {1, -1, 1})});
    const LightSet lights = world.gatherLights();
    ASSERT_EQ(lights.triangles.size(), 2u);
    for (const EmissiveTriangle& e : lights.triangles)
        EXPECT_LT(cross(e.p1 - e.p0, e.p2 - e.p0).y, 0.0f) << "the light's front faces down";
    const auto hit = world.geometry().intersect({{0.1f, 0, 0.1f}, {0, 1, 0}}, 0, 10);
    ASSERT_TRUE(hit);
    EXPECT_LT(hit->geometricNormal.y, 0.0f) << "a ray from below meets the front face";
}

// The mean of channel R over the image and its standard error, from the variance AOV.
struct MeanAndError {
    double mean = 0, standardError = 0;
};

MeanAndError meanRed(const Image& image) {
    const int r = image.channelIndex("R"), v = image.channelIndex("variance.R");
    double sum = 0, variance = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            sum += image.at(x, y, r);
            variance += image.at(x, y, v);
        }
    const double n = double(image.width()) * image.height();
    return {sum / n, std::sqrt(variance) / n};
}

TEST(MotionWorld, MirroredEmitterLightsTheFloorLikeTheTurnedOne) {
    const Scene scene = test::sceneFromJson(R"({
      "camera": {"position": [0, 1, 3], "look_at": [0, 0, 0], "fov": 40},
      "film": {"resolution": [24, 24], "spp": 16},
      "output": {"aovs": ["variance"]},
      "render": {"max_depth": 1, "seed": 5},
      "materials": {"floor": {"type": "diffuse", "albedo": [0.8, 0.8, 0.8]},
                    "lamp": {"type": "emissive", "radiance": [4, 4, 4]}},
      "objects": [{"name": "floor", "shape": "rectangle", "material": "floor", "scale": 6},
                  {"name": "lamp", "shape": "rectangle", "material": "lamp", "translation": [0, 1.5, 0],
                   "rotation": [1, 0, 0, 0]}]
    })");
    RenderWorld world(scene);
    const Camera camera = makeCamera(scene);
    const FrameRenderOptions options = frameOptions(scene);
    const Image turned = renderFrame(world, camera, options)->film.toImage();
    world.setObjectTransforms(std::vector<TrsTransform>{at({0, 0, 0}, {6, 6, 6}), at({0, 1.5, 0}, {1, -1, 1})});
    const Image mirrored = renderFrame(world, camera, options)->film.toImage();
    const MeanAndError a = meanRed(turned), b = meanRed(mirrored);
    ASSERT_GT(a.mean, 0.05) << "the lamp lights the floor";
    EXPECT_NEAR(a.mean, b.mean, 5 * std::hypot(a.standardError, b.standardError));
}

}  // namespace
}  // namespace versor
