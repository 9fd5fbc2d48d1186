// The motion AOV (renderer/render/motion_vectors.h), to the previous frame (motion.X/Y) and to
// the next (motionNext.X/Y): exactly 0 for a still scene and an unmoving object, the analytically
// projected offsets for an object moving, a camera panning, an object turning by quaternion keys,
// a child under an animated parent and keys that accelerate or hold, 0 where the camera ray
// missed and towards a frame whose camera the point is behind, bit-identical at any thread count,
// written to the EXR as float channels, and part of the render key.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <numbers>
#include <vector>

#include "renderer/core/error.h"
#include "renderer/image/image_reader.h"
#include "renderer/math/rotation_matrix.h"
#include "renderer/render/frame_poses.h"
#include "renderer/render/motion_vectors.h"
#include "renderer/render/render_key.h"
#include "renderer/render/sequence_renderer.h"
#include "tests/unit/image/temp_dir.h"
#include "tests/unit/render/render_test_support.h"

namespace versor {
namespace {

constexpr int kSize = 32;
constexpr double kDegrees = std::numbers::pi / 180.0;
// The camera's focal length in pixels: a 60 degree field of view over 32 pixels.
const double kFocal = 0.5 * kSize / std::tan(30.0 * kDegrees);
// Facing the camera: the rectangle (in the xz plane, facing +y) turned 90 degrees about x.
constexpr const char* kFacing = R"({"axis": [1, 0, 0], "angle": 90})";

// Frames 0 to 10, a camera at the origin (`camera` adds its orientation) and `objects`; `output`
// is the output object's keys but its aovs.
std::string animatedScene(const std::string& camera, const std::string& objects,
                          const std::string& output = R"("pixel_type": "float")") {
    return fmt::format(R"({{
  "animation": {{"first_frame": 0, "last_frame": 10}},
  "camera": {{"position": [0, 0, 0], "fov": 60{}}},
  "film": {{"resolution": [{}, {}], "spp": 16}},
  "output": {{"aovs": ["motion"], {}}},
  "render": {{"seed": 3, "max_depth": 0}},
  "materials": {{"m": {{"type": "diffuse"}}}},
  "objects": [{}],
  "environment": {{"color": [0.5, 0.5, 0.5]}}
}})",
                       camera, kSize, kSize, output, objects);
}

// Frame `frame` of `scene`, placed and rendered as a sequence renders it, with `threads` workers.
Image renderAt(const Scene& scene, std::int32_t frame, int threads = 0) {
    RenderWorld world(scene);
    std::vector<TrsTransform> parts;
    for (const Pose& pose : posesAt(scene, frame).objects) parts.push_back(pose.parts);
    world.setObjectTransforms(parts);
    FrameRenderOptions options = frameOptions(scene);
    options.frame = frame;
    options.threads = threads;
    const MotionVectors motion(scene, frame);
    options.motionVectors = &motion;
    return renderFrame(world, makeCamera(scene, frame), options)->film.toImage();
}

float channel(const Image& image, int x, int y, const char* name) { return image.at(x, y, image.channelIndex(name)); }

// The camera-space direction through the centre of pixel (x, y) of the camera at the origin, and
// the raster position of a camera-space point (as the scene's camera, written out here).
Vec3 directionThroughPixel(int x, int y) {
    return {(x + 0.5 - 0.5 * kSize) / kFocal, (0.5 * kSize - y - 0.5) / kFocal, -1};
}
Vec2 project(const Vec3& p) { return {0.5 * kSize + kFocal * p.x / -p.z, 0.5 * kSize - kFocal * p.y / -p.z}; }

Mat3 turnAboutY(double degrees) {
    return toMat3(Quaternion(0, std::sin(0.5 * degrees * kDegrees), 0, std::cos(0.5 * degrees * kDegrees)));
}
Mat3 turnAboutZ(double degrees) {
    return toMat3(Quaternion(0, 0, std::sin(0.5 * degrees * kDegrees), std::cos(0.5 * degrees * kDegrees)));
}

// The motion a pixel's point has: to the previous frame and to the next.
struct Motion {
    Vec2 toPrevious, toNext;
};

// Checks every pixel the geometry covers wholly (A = 1) against expected(x, y), the motion at
// its centre, within 1e-3 pixels; returns how many there were. The pixel's value is the mean
// over its samples' positions, but the motion varies so little over a pixel here that the two
// differ by at most 1e-4 pixels (measured: these tests pass at 2e-5 but for a few pixels).
template <typename Expected>
int expectMotion(const Image& image, Expected expected) {
    int covered = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            if (channel(image, x, y, "A") != 1.0f) continue;
            ++covered;
            const Motion motion = expected(x, y);
            EXPECT_NEAR(channel(image, x, y, "motion.X"), motion.toPrevious.x, 1e-3) << "pixel " << x << ", " << y;
            EXPECT_NEAR(channel(image, x, y, "motion.Y"), motion.toPrevious.y, 1e-3) << "pixel " << x << ", " << y;
            EXPECT_NEAR(channel(image, x, y, "motionNext.X"), motion.toNext.x, 1e-3) << "pixel " << x << ", " << y;
            EXPECT_NEAR(channel(image, x, y, "motionNext.Y"), motion.toNext.y, 1e-3) << "pixel " << x << ", " << y;
        }
    return covered;
}

TEST(MotionVectorsRender, AStillSceneAndAnUnmovingObjectAreExactlyZero) {
    const Scene still = test::sceneFromJson(R"({
      "camera": {"position": [0, 3, 3], "look_at": [0, 0, 0], "fov": 60},
      "film": {"resolution": [16, 16], "spp": 4},
      "output": {"aovs": ["motion"]},
      "materials": {"m": {"type": "diffuse"}},
      "objects": [{"shape": "box", "material": "m", "rotation": {"axis": [1, 1, 0], "angle": 30}},
                  {"shape": "rectangle", "material": "m", "scale": 40, "translation": [0, -0.5, 0]}]})");
    const Image image = renderAt(still, 0);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            ASSERT_EQ(channel(image, x, y, "A"), 1.0f);
            for (const char* name : {"motion.X", "motion.Y", "motionNext.X", "motionNext.Y"})
                EXPECT_EQ(channel(image, x, y, name), 0.0f) << name << " " << x << ", " << y;
        }

    // An animation: the left half is a wall that does not move (exactly 0), the right half one
    // that slides up (not 0).
    const Scene animated = test::sceneFromJson(
        animatedScene("", fmt::format(R"({{"shape": "rectangle", "material": "m", "rotation": {0}, "scale": 8,
                            "translation": [-4.02, 0, -5]}},
                           {{"shape": "rectangle", "material": "m", "rotation": {0}, "scale": 8,
                            "translation": {{"start": [4.02, -1, -5], "end": [4.02, 1, -5]}}}})",
                                      kFacing)));
    const Image frame = renderAt(animated, 5);
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize / 2; ++x)
            for (const char* name : {"motion.X", "motion.Y", "motionNext.X", "motionNext.Y"})
                EXPECT_EQ(channel(frame, x, y, name), 0.0f) << name << " " << x << ", " << y;
        // 0.2 units lower in the frame before: 0.2 / 5 of the focal length down the image; as
        // much higher in the frame after.
        EXPECT_NEAR(channel(frame, kSize - 2, y, "motion.Y"), 0.2 / 5 * kFocal, 1e-3) << y;
        EXPECT_NEAR(channel(frame, kSize - 2, y, "motionNext.Y"), -0.2 / 5 * kFocal, 1e-3) << y;
    }
}

TEST(MotionVectorsRender, AnObjectMovingAcrossTheViewMovesByItsProjectedOffset) {
    // +1 in x a frame at distance 5: the frame before, every point was 1/5 of the focal length
    // to the left, and the frame after it will be as far to the right.
    const Scene scene = test::sceneFromJson(
        animatedScene("", fmt::format(R"({{"shape": "rectangle", "material": "m", "rotation": {}, "scale": 8,
                            "translation": {{"start": [-5, 0, -5], "end": [5, 0, -5]}}}})",
                                      kFacing)));
    const Image image = renderAt(scene, 5);
    EXPECT_EQ(expectMotion(image, [](int, int) { return Motion{{-kFocal / 5, 0}, {kFocal / 5, 0}}; }), kSize * kSize);
}

TEST(MotionVectorsRender, KeysThatAccelerateOrHoldGiveTheNextFrameItsOwnOffset) {
    // Keys at distance 5: x = -5, 0, 2 at frames 0, 5, 6, so 1 a frame up to frame 5 and 2 in the
    // frame after it; after frame 6 the track holds.
    const Scene scene = test::sceneFromJson(
        animatedScene("", fmt::format(R"({{"shape": "rectangle", "material": "m", "rotation": {}, "scale": 8,
                            "keyframes": [{{"frame": 0, "translation": [-5, 0, -5]}},
                                          {{"frame": 5, "translation": [0, 0, -5]}},
                                          {{"frame": 6, "translation": [2, 0, -5]}}]}})",
                                      kFacing)));
    EXPECT_EQ(expectMotion(renderAt(scene, 5),
                           [](int, int) {
                               return Motion{{-kFocal / 5, 0}, {2 * kFocal / 5, 0}};
                           }),
              kSize * kSize);
    // At the last key the frame before is 2 to the left and the frame after the same: exactly 0.
    const Image last = renderAt(scene, 6);
    EXPECT_GT(expectMotion(last, [](int, int) { return Motion{{-2 * kFocal / 5, 0}, {0, 0}}; }), kSize * kSize / 2);
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            EXPECT_EQ(channel(last, x, y, "motionNext.X"), 0.0f) << x << ", " << y;
            EXPECT_EQ(channel(last, x, y, "motionNext.Y"), 0.0f) << x << ", " << y;
        }
}

TEST(MotionVectorsRender, PixelsThatMissAreZeroAndPartlyCoveredOnesTheMeanOfTheirHits) {
    const Scene scene = test::sceneFromJson(
        animatedScene("", fmt::format(R"({{"shape": "rectangle", "material": "m", "rotation": {}, "scale": 2,
                            "translation": {{"start": [-5, 0, -5], "end": [5, 0, -5]}}}})",
                                      kFacing)));
    const Image image = renderAt(scene, 5);
    int missed = 0, partial = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const float alpha = channel(image, x, y, "A");
            const double expected = alpha > 0.0f ? -kFocal / 5 : 0.0;
            const double expectedNext = alpha > 0.0f ? kFocal / 5 : 0.0;
            missed += alpha == 0.0f;
            partial += alpha > 0.0f && alpha < 1.0f;
            EXPECT_NEAR(channel(image, x, y, "motion.X"), expected, 1e-3) << x << ", " << y;
            EXPECT_NEAR(channel(image, x, y, "motionNext.X"), expectedNext, 1e-3) << x << ", " << y;
            if (alpha == 0.0f) {
                EXPECT_EQ(channel(image, x, y, "motion.X"), 0.0f);
                EXPECT_EQ(channel(image, x, y, "motionNext.X"), 0.0f);
            }
            // Only x changes, and in the same arithmetic: y is exactly the same in all frames.
            EXPECT_EQ(channel(image, x, y, "motion.Y"), 0.0f);
            EXPECT_EQ(channel(image, x, y, "motionNext.Y"), 0.0f);
        }
    EXPECT_GT(missed, kSize * kSize / 2);
    EXPECT_GT(partial, 0);
}

TEST(MotionVectorsRender, APointBehindACameraHasNoMotionTowardsThatFrameOnly) {
    // Keys at frames 4, 5 and 6: at frame 5 the square is 2 in front of the camera; at one of
    // the others it is 1 behind, at the other 1 to the left or right at the same distance (half
    // the focal length across the image).
    const auto keyed = [](const char* before, const char* after) {
        return test::sceneFromJson(
            animatedScene("", fmt::format(R"({{"shape": "rectangle", "material": "m", "rotation": {}, "scale": 8,
                            "keyframes": [{{"frame": 4, "translation": {}}}, {{"frame": 5, "translation": [0.3, 0, -2]}},
                                          {{"frame": 6, "translation": {}}}]}})",
                                          kFacing, before, after)));
    };
    const Image behindBefore = renderAt(keyed("[0.3, 0, 1]", "[1.3, 0, -2]"), 5);
    EXPECT_EQ(expectMotion(behindBefore, [](int, int) { return Motion{{0, 0}, {kFocal / 2, 0}}; }), kSize * kSize);
    const Image behindAfter = renderAt(keyed("[-0.7, 0, -2]", "[0.3, 0, 1]"), 5);
    EXPECT_EQ(expectMotion(behindAfter, [](int, int) { return Motion{{-kFocal / 2, 0}, {0, 0}}; }), kSize * kSize);
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            EXPECT_EQ(channel(behindBefore, x, y, "motion.X"), 0.0f) << x << ", " << y;
            EXPECT_EQ(channel(behindAfter, x, y, "motionNext.X"), 0.0f) << x << ", " << y;
        }
}

TEST(MotionVectorsRender, AnOrthographicCameraSeesTheOffsetAtItsScale) {
    // An image 4 units tall over 32 pixels: 1 unit a frame is 8 pixels, whatever the distance.
    const Scene scene = test::sceneFromJson(fmt::format(R"({{
      "animation": {{"first_frame": 0, "last_frame": 10}},
      "camera": {{"position": [0, 0, 0], "type": "orthographic", "height": 4}},
      "film": {{"resolution": [{0}, {0}], "spp": 4}},
      "output": {{"aovs": ["motion"]}},
      "render": {{"max_depth": 0}},
      "materials": {{"m": {{"type": "diffuse"}}}},
      "objects": [{{"shape": "rectangle", "material": "m", "rotation": {1}, "scale": 8,
                   "translation": {{"start": [-5, 0, -7], "end": [5, 0, -7]}}}}]}})",
                                                        kSize, kFacing));
    EXPECT_EQ(expectMotion(renderAt(scene, 5), [](int, int) { return Motion{{-8, 0}, {8, 0}}; }), kSize * kSize);
}

TEST(MotionVectorsRender, ACameraPanningOverAStillSceneMatchesTheTurnedProjection) {
    // The camera turns 1 degree a frame about +y; a still wall fills the view. The frame before,
    // a point seen in direction d was seen in direction turnAboutY(1) d of that camera, whatever
    // its distance; the frame after it will be seen in direction turnAboutY(-1) d.
    const Scene scene = test::sceneFromJson(animatedScene(
        R"(, "orientation": {"start": {"axis": [0, 1, 0], "angle": 0}, "end": {"axis": [0, 1, 0], "angle": 10}})",
        fmt::format(R"({{"shape": "rectangle", "material": "m", "rotation": {}, "scale": 100,
                        "translation": [0, 0, -5]}})",
                    kFacing)));
    const Image image = renderAt(scene, 5);
    const int covered = expectMotion(image, [](int x, int y) {
        const Vec3 d = directionThroughPixel(x, y);
        const Vec2 centre{x + 0.5, y + 0.5};
        return Motion{project(turnAboutY(1) * d) - centre, project(turnAboutY(-1) * d) - centre};
    });
    EXPECT_EQ(covered, kSize * kSize);
    EXPECT_GT(std::abs(channel(image, 0, 0, "motion.X")), 0.4f);  // about the focal length / 57
    EXPECT_GT(std::abs(channel(image, 0, 0, "motionNext.X")), 0.4f);
}

TEST(MotionVectorsRender, AnObjectTurningByQuaternionKeysMatchesTheTurnedPoint) {
    // A square 3 wide at distance 5 turning about the vertical axis through its centre, 4
    // degrees a frame, from quaternion keys (slerp).
    const auto about = [](double x, double y, double z, double degrees) {
        const double s = std::sin(0.5 * degrees * kDegrees);
        return Quaternion(x * s, y * s, z * s, std::cos(0.5 * degrees * kDegrees));
    };
    const Quaternion facing = about(1, 0, 0, 90);
    const auto text = [](const Quaternion& q) {
        return fmt::format("[{:.17g}, {:.17g}, {:.17g}, {:.17g}]", q.x, q.y, q.z, q.w);
    };
    const Scene scene = test::sceneFromJson(
        animatedScene("", fmt::format(R"({{"shape": "rectangle", "material": "m", "scale": 3, "translation": [0, 0, -5],
                            "keyframes": [{{"frame": 0, "rotation": {}}}, {{"frame": 10, "rotation": {}}}]}})",
                                      text(facing), text(about(0, 1, 0, 40) * facing))));
    const Image image = renderAt(scene, 5);
    const Vec3 centre{0, 0, -5};
    const int covered = expectMotion(image, [&](int x, int y) {
        // Where the pixel's ray meets the square at frame 5 (turned 20 degrees), and that point
        // on the square at frame 4 (turned 16): turned back by 4 degrees about the centre; at
        // frame 6 (turned 24), on by 4.
        const Vec3 d = directionThroughPixel(x, y);
        const Vec3 normal = turnAboutY(20) * Vec3{0, 0, 1};
        const Vec3 hit = d * (dot(centre, normal) / dot(d, normal));
        const Vec2 pixel{x + 0.5, y + 0.5};
        return Motion{project(centre + turnAboutY(-4) * (hit - centre)) - pixel,
                      project(centre + turnAboutY(4) * (hit - centre)) - pixel};
    });
    EXPECT_GT(covered, 50);
    EXPECT_GT(std::abs(channel(image, kSize / 2 + 6, kSize / 2, "motion.X")), 0.05f);
    EXPECT_GT(std::abs(channel(image, kSize / 2 + 6, kSize / 2, "motionNext.X")), 0.05f);
}

TEST(MotionVectorsRender, AChildUnderAnAnimatedParentMovesByTheComposedTransform) {
    // The child (fixed, relative to its parent) is a wall offset 0.5 along the parent's x; the
    // parent slides +1 in x and turns 2 degrees about the view axis a frame, as a glTF node's
    // parent would (AnimatedTransform::parent).
    Scene scene = test::sceneFromJson(
        animatedScene("", fmt::format(R"({{"shape": "rectangle", "material": "m", "rotation": {}, "scale": 8,
                            "translation": [0.5, 0, 0]}})",
                                      kFacing)));
    auto parent = std::make_shared<AnimatedTransform>();
    parent->translation = VectorTrack({{0, {-5, 0, -5}}, {10, {5, 0, -5}}}, VectorInterpolation::Linear);
    parent->rotation = RotationTrack(
        {{0, Quaternion::identity(), {}}, {10, Quaternion(0, 0, std::sin(10 * kDegrees), std::cos(10 * kDegrees)), {}}},
        RotationInterpolation::Slerp);
    scene.objects[0].worldFromObject.parent = parent;
    const Image image = renderAt(scene, 5);
    const int covered = expectMotion(image, [](int x, int y) {
        // At frame 5 the parent is at (0, 0, -5) turned 10 degrees, at frame 4 at (-1, 0, -5)
        // turned 8, at frame 6 at (1, 0, -5) turned 12: a point of the wall moves by the parent's
        // change of pose.
        const Vec3 d = directionThroughPixel(x, y);
        const Vec3 hit = d * 5.0;
        const Vec3 now{0, 0, -5}, before{-1, 0, -5}, after{1, 0, -5};
        const Vec2 pixel{x + 0.5, y + 0.5};
        return Motion{project(before + turnAboutZ(-2) * (hit - now)) - pixel,
                      project(after + turnAboutZ(2) * (hit - now)) - pixel};
    });
    EXPECT_EQ(covered, kSize * kSize);
}

TEST(MotionVectorsRender, IsBitIdenticalAtOneAndTwoThreads) {
    const Scene scene = test::sceneFromJson(animatedScene(
        R"(, "orientation": {"start": {"axis": [0, 1, 0], "angle": 0}, "end": {"axis": [1, 1, 0], "angle": 10}})",
        fmt::format(
            R"({{"shape": "sphere", "material": "m", "translation": {{"start": [-2, 0, -4], "end": [2, 1, -4]}}}})")));
    const Image one = renderAt(scene, 6, 1), two = renderAt(scene, 6, 2);
    ASSERT_EQ(one.data().size(), two.data().size());
    EXPECT_EQ(std::memcmp(one.data().data(), two.data().data(), one.data().size() * sizeof(float)), 0);
}

TEST(MotionVectorsRender, ASequenceWritesMotionAsFloatChannels) {
    test::TempDir dir;
    const Scene scene = test::sceneFromJson(
        animatedScene("",
                      fmt::format(R"({{"shape": "rectangle", "material": "m", "rotation": {}, "scale": 8,
                            "translation": {{"start": [-5, 0, -5], "end": [5, 0, -5]}}}})",
                                  kFacing),
                      fmt::format(R"("path": "{}", "pixel_type": "half")", dir.file("f.####.exr"))));
    SequenceOptions options;
    options.frames = {5};
    const SequenceResult result = renderSequence(scene, options);
    ASSERT_EQ(result.frames.size(), 1u);
    const Image image = readImage(result.frames[0].exrPath);
    EXPECT_NEAR(channel(image, 3, 20, "motion.X"), -kFocal / 5, 1e-3);
    EXPECT_EQ(channel(image, 3, 20, "motion.Y"), 0.0f);
    EXPECT_NEAR(channel(image, 3, 20, "motionNext.X"), kFocal / 5, 1e-3);
    EXPECT_EQ(channel(image, 3, 20, "motionNext.Y"), 0.0f);
    auto input = OIIO::ImageInput::open(result.frames[0].exrPath);
    ASSERT_TRUE(input);
    const OIIO::ImageSpec& spec = input->spec();
    for (int c = 0; c < spec.nchannels; ++c) {
        if (spec.channelnames[std::size_t(c)].starts_with("motion")) {
            EXPECT_EQ(spec.channelformat(c), OIIO::TypeDesc::FLOAT) << spec.channelnames[std::size_t(c)];
        }
    }
    for (const char* name : {"motion.X", "motion.Y", "motionNext.X", "motionNext.Y"})
        EXPECT_GE(spec.channelindex(name), 0) << name;
    // Probing the frame (an estimate's render) takes the AOV too.
    EXPECT_TRUE(probeFrame(scene, 5));
    // A frame written without the AOV is not the same frame for --resume.
    Scene without = scene;
    without.output.aovs.motion = false;
    EXPECT_NE(renderKey(scene, 5), renderKey(without, 5));
}

TEST(MotionVectorsRender, UnderMotionBlurTheVectorsAreThoseOfTheFramesOwnTime) {
    // The shutter opens on the frame for half a frame, so the samples see the square up to 0.5
    // further on; measured from their own times the mean would be about 1.25 / 5 of the focal
    // length, from the frame's it is 1 / 5 (to the previous frame and to the next alike).
    test::TempDir dir;
    Scene scene = test::sceneFromJson(
        animatedScene("",
                      fmt::format(R"({{"shape": "rectangle", "material": "m", "rotation": {}, "scale": 8,
                            "translation": {{"start": [-5, 0, -5], "end": [5, 0, -5]}}}})",
                                  kFacing),
                      fmt::format(R"("path": "{}", "pixel_type": "float")", dir.file("f.####.exr"))));
    scene.animation.shutter = {0.0, 0.5};
    SequenceOptions options;
    options.frames = {5};
    const Image image = readImage(renderSequence(scene, options).frames.at(0).exrPath);
    EXPECT_EQ(expectMotion(image, [](int, int) { return Motion{{-kFocal / 5, 0}, {kFocal / 5, 0}}; }), kSize * kSize);
}

TEST(MotionVectorsRender, RenderingTheAovWithoutMotionVectorsIsAnError) {
    const Scene scene =
        test::sceneFromJson(animatedScene("", R"({"shape": "sphere", "material": "m", "translation": [0, 0, -4]})"));
    EXPECT_THROW(test::renderImage(scene), Error);
}

TEST(MotionVectorsRender, ACameraThatIsNoCameraAtTheFrameBeforeOrAfterIsAnErrorNamingThatFrame) {
    // Scaled before frame 0 (which no scene file can say, but a transform can).
    Scene scene = test::sceneFromJson(animatedScene("", R"({"shape": "sphere", "material": "m"})"));
    scene.camera.worldFromCamera.scale = VectorTrack({{-1, {2, 2, 2}}, {0, {1, 1, 1}}}, VectorInterpolation::Linear);
    try {
        const MotionVectors motion(scene, 0);
        FAIL() << "no error";
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_EQ(message.rfind("test.json: the camera at frame -1, the one before frame 0 that the motion AOV needs: "
                                "camera: worldFromCamera must be a rotation and translation only",
                                0),
                  0u)
            << message;
    }
    // Scaled after frame 10: the camera of the frame after the last.
    scene.camera.worldFromCamera.scale = VectorTrack({{10, {1, 1, 1}}, {11, {2, 2, 2}}}, VectorInterpolation::Linear);
    try {
        const MotionVectors motion(scene, 10);
        FAIL() << "no error";
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_EQ(message.rfind("test.json: the camera at frame 11, the one after frame 10 that the motion AOV needs: "
                                "camera: worldFromCamera must be a rotation and translation only",
                                0),
                  0u)
            << message;
    }
}

}  // namespace
}  // namespace versor
