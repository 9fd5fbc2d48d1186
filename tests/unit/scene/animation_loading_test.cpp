// Reading animated scenes: the animation section, the start/end, keyframe and spin forms of
// object and camera transforms, and every bad input named by its place in the file.
#include "renderer/scene/scene_loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <string>

#include "renderer/math/degrees.h"
#include "renderer/math/quaternion.h"
#include "renderer/math/rotation_matrix.h"
#include "tests/unit/scene/scene_test_support.h"

namespace versor {
namespace {

using test::sceneErrorOf;

const std::string kDataDir = std::string(VERSOR_SOURCE_DIR) + "/tests/data/loader";

Scene load(const std::string& text) { return loadSceneFromString(text, "t.json", kDataDir); }

// An animated scene of frames 1-49 with one box whose keys are `object` (spliced in).
std::string animated(const std::string& object, const std::string& camera = R"({"position": [0, 0, 5]})") {
    return R"({"animation": {"first_frame": 1, "last_frame": 49, "fps": 24},
  "camera": )" +
           camera + R"(,
  "materials": {"white": {"type": "diffuse"}},
  "objects": [{"shape": "box", "material": "white", )" +
           object + "}]}";
}

void expectErrorAt(const std::string& text, const std::string& pointer, const std::string& words) {
    const SceneError error = sceneErrorOf([&] { load(text); });
    EXPECT_EQ(error.pointer(), pointer) << error.what();
    EXPECT_NE(error.message().find(words), std::string::npos) << error.what();
    EXPECT_GT(error.line(), 0) << error.what();
}

double degreesBetween(const Quaternion& a, const Quaternion& b) { return radiansToDegrees(angularDistance(a, b)); }

TEST(AnimationLoading, ReadsTheAnimationSection) {
    const Scene scene = load(R"({"animation": {"first_frame": -2, "last_frame": 10, "fps": 30, "shutter": 0.5},
      "camera": {}, "objects": []})");
    EXPECT_TRUE(scene.animation.animated);
    EXPECT_EQ(scene.animation.firstFrame, -2);
    EXPECT_EQ(scene.animation.lastFrame, 10);
    EXPECT_EQ(scene.animation.framesPerSecond, 30);
    EXPECT_EQ(scene.animation.shutter.open, -0.25);
    EXPECT_EQ(scene.animation.shutter.close, 0.25);
    EXPECT_EQ(scene.animation.timeOf(4), 0.5);
    const Scene still = load(R"({"camera": {}, "objects": []})");
    EXPECT_FALSE(still.animation.animated);
    EXPECT_FALSE(still.animation.shutter.isOpen());
}

TEST(AnimationLoading, StartAndEndSpanTheFrameRange) {
    const Scene scene = load(animated(R"("translation": {"start": [0, 0, 0], "end": [4, 0, 0]},
      "orientation": {"start": [0, 0, 0, 1], "end": {"axis": [0, 1, 0], "angle": 90}})"));
    const AnimatedTransform& t = scene.objects[0].worldFromObject;
    EXPECT_EQ(t.at(1).translation, (Vec3{0, 0, 0}));
    EXPECT_EQ(t.at(49).translation, (Vec3{4, 0, 0}));
    EXPECT_EQ(t.at(25).translation, (Vec3{2, 0, 0}));
    EXPECT_NEAR(degreesBetween(t.at(25).rotation, quaternionFromAxisAngleDegrees({0, 1, 0}, 45)), 0.0, 1e-9);
    EXPECT_FALSE(t.isConstant());
}

TEST(AnimationLoading, PartsNoKeyGivesMayBeFixedBesideKeyframes) {
    const Scene scene = load(animated(R"("scale": 0.5, "translation": [1, 2, 3],
      "keyframes": [{"frame": 1, "rotation": [0, 0, 0, 1]}, {"frame": 9, "rotation": {"axis": [0, 1, 0], "angle": 80}}])"));
    const TrsTransform mid = scene.objects[0].worldFromObject.at(5);
    EXPECT_EQ(mid.scale, (Vec3{0.5, 0.5, 0.5}));
    EXPECT_EQ(mid.translation, (Vec3{1, 2, 3}));
    EXPECT_NEAR(degreesBetween(mid.rotation, quaternionFromAxisAngleDegrees({0, 1, 0}, 40)), 0.0, 1e-9);
}

TEST(AnimationLoading, KeyframesMakeOneTrackPerPart) {
    const Scene scene = load(animated(R"("interpolation": {"rotation": "step", "translation": "linear"},
      "keyframes": [
        {"frame": 1, "translation": [0, 0, 0], "rotation": [0, 0, 0, 1]},
        {"frame": 11, "translation": [10, 0, 0]},
        {"frame": 21, "rotation": {"axis": [0, 0, 1], "angle": 90}, "scale": 2}])"));
    const AnimatedTransform& t = scene.objects[0].worldFromObject;
    EXPECT_EQ(t.at(6).translation, (Vec3{5, 0, 0}));
    EXPECT_EQ(t.at(30).translation, (Vec3{10, 0, 0}));     // held after the last translation key
    EXPECT_EQ(t.at(20).rotation, Quaternion::identity());  // step holds until the next key
    EXPECT_NEAR(degreesBetween(t.at(21).rotation, quaternionFromAxisAngleDegrees({0, 0, 1}, 90)), 0.0, 1e-12);
    EXPECT_EQ(t.at(1).scale, (Vec3{2, 2, 2}));  // the only scale key holds everywhere
}

TEST(AnimationLoading, OppositeSignsOfTheEndKeyStillTakeTheShortWay) {
    // 90 degrees about y, written once as q and once as -q: the same motion.
    const Scene plus = load(
        animated(R"("orientation": {"start": [0, 0, 0, 1], "end": [0, 0.70710678118654752, 0, 0.70710678118654752]})"));
    const Scene minus = load(animated(
        R"("orientation": {"start": [0, 0, 0, 1], "end": [0, -0.70710678118654752, 0, -0.70710678118654752]})"));
    for (double f = 1; f <= 49; f += 4) {
        const Mat4 a = toMatrix(plus.objects[0].worldFromObject.at(f));
        const Mat4 b = toMatrix(minus.objects[0].worldFromObject.at(f));
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) EXPECT_NEAR(a.m[r][c], b.m[r][c], 1e-12) << "frame " << f;
    }
    EXPECT_NEAR(degreesBetween(minus.objects[0].worldFromObject.at(25).rotation, Quaternion::identity()), 45.0, 1e-9);
}

TEST(AnimationLoading, ALongPathGoesTheOtherWayRound) {
    const Scene scene = load(animated(R"("path": "long",
      "orientation": {"start": [0, 0, 0, 1], "end": {"axis": [0, 1, 0], "angle": 90}})"));
    // Half of the 270-degree way round: 135 degrees about -y.
    EXPECT_NEAR(degreesBetween(scene.objects[0].worldFromObject.at(25).rotation,
                               quaternionFromAxisAngleDegrees({0, 1, 0}, -135)),
                0.0, 1e-9);
}

TEST(AnimationLoading, ASpinLoopsWithoutRepeatingItsFirstFrame) {
    const Scene scene =
        load(animated(R"("rotation": {"axis": [1, 0, 0], "angle": 30}, "spin": {"axis": [0, 1, 0], "turns": 1})"));
    const AnimatedTransform& t = scene.objects[0].worldFromObject;
    const Quaternion base = quaternionFromAxisAngleDegrees({1, 0, 0}, 30);
    // 49 frames of one turn: 360/49 degrees a frame, the turn completing at frame 50.
    EXPECT_NEAR(degreesBetween(t.at(1).rotation, base), 0.0, 1e-12);
    EXPECT_NEAR(degreesBetween(t.at(2).rotation, quaternionFromAxisAngleDegrees({0, 1, 0}, 360.0 / 49) * base), 0.0,
                1e-9);
    EXPECT_GT(degreesBetween(t.at(49).rotation, base), 360.0 / 49 * 0.99);
}

TEST(AnimationLoading, ASpinTurnsAboutThePivotWhereverTheOriginIs) {
    // The pivot (2, 0, 1) of the object sits at translation + pivot = (3, 0, 1) at every frame.
    const Scene scene =
        load(animated(R"("translation": [1, 0, 0], "pivot": [2, 0, 1], "spin": {"axis": [0, 1, 0], "turns": 1})"));
    const AnimatedTransform& t = scene.objects[0].worldFromObject;
    EXPECT_EQ(t.pivot, (Vec3{2, 0, 1}));
    for (const int frame : {1, 13, 30, 49}) {
        const Mat4 m = toMatrix(t.at(frame));
        const Vec3 pivot = transformPoint(m, Vec3{2, 0, 1});
        EXPECT_NEAR(length(pivot - Vec3{3, 0, 1}), 0.0, 1e-12) << "frame " << frame;
        // Any other point keeps its distance from the pivot's vertical axis.
        const Vec3 corner = transformPoint(m, Vec3{2.5, 0.5, 1.5}) - Vec3{3, 0, 1};
        EXPECT_NEAR(std::hypot(corner.x, corner.z), std::sqrt(0.5), 1e-12) << "frame " << frame;
    }
    // Keyframed and fixed objects take one too.
    const Scene keyed =
        load(animated(R"("pivot": [0, 1, 0], "keyframes": [{"frame": 1, "scale": 1}, {"frame": 49, "scale": 3}])"));
    EXPECT_EQ(transformPoint(toMatrix(keyed.objects[0].worldFromObject.at(49)), Vec3{0, 1, 0}), (Vec3{0, 1, 0}));
}

TEST(AnimationLoading, CameraKeysAimAtTheirLookAtPoints) {
    const Scene scene = load(animated("\"translation\": [0, 0, 0]", R"({"interpolation": "slerp", "keyframes": [
        {"frame": 1, "position": [0, 0, 5], "look_at": [0, 0, 0]},
        {"frame": 49, "position": [5, 0, 0], "look_at": [0, 0, 0]}]})"));
    const TrsTransform end = scene.camera.worldFromCamera.at(49);
    // The camera looks down its -z: at the end that is -x, toward the origin.
    const Vec3 forward = transformVector(toMatrix(end), Vec3{0, 0, -1});
    EXPECT_NEAR(forward.x, -1.0, 1e-12);
    EXPECT_NEAR(
        degreesBetween(scene.camera.worldFromCamera.at(25).rotation, quaternionFromAxisAngleDegrees({0, 1, 0}, 45)),
        0.0, 1e-9);
}

TEST(AnimationLoading, AnAnimatedScaleMayPassThroughZero) {
    const Scene scene = load(animated(R"("scale": {"start": 1, "end": 0})"));
    EXPECT_EQ(scene.objects[0].worldFromObject.at(49).scale, (Vec3{0, 0, 0}));
    expectErrorAt(animated(R"("scale": 0)"), "/objects/0/scale", "scale of 0");
}

TEST(AnimationLoading, BadAnimationInputIsNamedByItsPlace) {
    expectErrorAt(
        animated(R"("keyframes": [{"frame": 5, "rotation": [0, 0, 0, 1]}, {"frame": 5, "rotation": [0, 0, 0, 1]}])"),
        "/objects/0/keyframes/1/frame", "must increase");
    expectErrorAt(animated(R"("keyframes": [])"), "/objects/0/keyframes", "a list of keys");
    expectErrorAt(animated(R"("keyframes": [{"frame": 1}])"), "/objects/0/keyframes", "no key gives");
    expectErrorAt(animated(R"("keyframes": [{"frame": 1, "rotaton": [0, 0, 0, 1]}])"), "/objects/0/keyframes/0/rotaton",
                  "rotation");
    expectErrorAt(animated(R"("scale": 2, "keyframes": [{"frame": 1, "scale": 1}])"), "/objects/0/scale", "not both");
    expectErrorAt(animated(R"("spin": {"turns": 1}, "keyframes": [{"frame": 1, "scale": 1}])"), "/objects/0/spin",
                  "cannot be combined");
    expectErrorAt(animated(R"("orientation": {"start": [0, 0, 0, 0], "end": [0, 0, 0, 1]})"),
                  "/objects/0/orientation/start", "length 0");
    expectErrorAt(animated(R"("orientation": {"start": [0, 0, 0, 1]})"), "/objects/0/orientation", "end");
    expectErrorAt(animated(R"("interpolation": "slurp", "orientation": {"start": [0, 0, 0, 1], "end": [0, 0, 0, 1]})"),
                  "/objects/0/interpolation", "slerp");
    expectErrorAt(
        animated(
            R"("path": "long", "interpolation": "squad", "orientation": {"start": [0, 0, 0, 1], "end": [0, 0, 0, 1]})"),
        "/objects/0/path", "slerp");
    expectErrorAt(animated(R"("spin": {"axis": [0, 0, 0], "turns": 1})"), "/objects/0/spin/axis", "zero vector");
    expectErrorAt(animated(R"("pivot": {"start": [0, 0, 0], "end": [1, 0, 0]})"), "/objects/0/pivot", "not animated");
    expectErrorAt(animated(R"("pivot": [1, 2])"), "/objects/0/pivot", "a pivot [x, y, z]");
    expectErrorAt(animated(R"("pivott": [1, 2, 3])"), "/objects/0/pivott", "pivot");
    expectErrorAt(animated(R"("spin": {"turns": 1, "degrees": 360})"), "/objects/0/spin", "exactly one");
    expectErrorAt(animated(R"("spin": {"turns": 1, "start_frame": 10, "end_frame": 5})"), "/objects/0/spin",
                  "must come after");
    expectErrorAt(R"({"camera": {}, "materials": {"white": {"type": "diffuse"}},
                      "objects": [{"shape": "box", "material": "white", "translation": {"start": [0, 0, 0], "end": [1, 0, 0]}}]})",
                  "/objects/0/translation", "\"animation\" section");
    expectErrorAt(R"({"animation": {"first_frame": 5, "last_frame": 2}, "camera": {}, "objects": []})",
                  "/animation/last_frame", "comes before");
    expectErrorAt(
        R"({"animation": {"first_frame": 1, "last_frame": 2, "shutter": {"open": 0.5, "close": 0}}, "camera": {}, "objects": []})",
        "/animation/shutter/close", "closes before it opens");
}

// Beyond these limits the loader used to let std::invalid_argument (a spin of too many turns)
// reach std::terminate, or accept a billion frames that every tool then listed.
TEST(AnimationLoading, SpinsAndAnimationsBeyondTheirLimitsAreNamedByTheirPlace) {
    expectErrorAt(animated(R"("spin": {"turns": 40000})"), "/objects/0/spin/turns",
                  "a spin of at most 12000000 degrees (33333.3 turns) either way is allowed, found 14400000 degrees");
    expectErrorAt(animated(R"("spin": {"degrees": -12000001})"), "/objects/0/spin/degrees", "at most 12000000 degrees");
    EXPECT_NO_THROW(load(animated(R"("spin": {"degrees": 12000000})")));
    // 100,000 keys over one frame fall on the same frame: spinKeys' own check, now located.
    expectErrorAt(
        animated(R"("spin": {"degrees": 12000000, "start_frame": 1, "end_frame": 1.0000000000001, "loop": false})"),
        "/objects/0/spin", "too fast to key");
    expectErrorAt(R"({"animation": {"first_frame": 1, "last_frame": 1000000000}, "camera": {}, "objects": []})",
                  "/animation/last_frame", "an animation may have at most 1000000 frames, found 1000000000");
    const Scene longest =
        load(R"({"animation": {"first_frame": -5, "last_frame": 999994}, "camera": {}, "objects": []})");
    EXPECT_EQ(std::int64_t(longest.animation.lastFrame) - longest.animation.firstFrame + 1, kMaxAnimationFrames);
}

// The format reference's animated example must stay a scene that loads.
TEST(AnimationLoading, TheReferenceAnimationExampleLoads) {
    std::ifstream file(std::string(VERSOR_SOURCE_DIR) + "/scenes/README.md");
    const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    const std::size_t section = text.find("## Animation");
    ASSERT_NE(section, std::string::npos);
    const std::size_t begin = text.find("```json\n", section);
    ASSERT_NE(begin, std::string::npos);
    const std::size_t end = text.find("```", begin + 8);
    const Scene scene = loadSceneFromString(text.substr(begin + 8, end - begin - 8), "scenes/README.md", kDataDir);
    EXPECT_TRUE(scene.animation.animated);
    ASSERT_EQ(scene.objects.size(), 3u);
    for (const SceneObject& object : scene.objects) EXPECT_FALSE(object.worldFromObject.isConstant()) << object.name;
}

}  // namespace
}  // namespace versor
