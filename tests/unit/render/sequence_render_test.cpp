// Rendering sequences: a frame of an animation is exactly the still of its pose, mesh BVHs are
// built once for a whole sequence, frames land at their pattern's paths, --resume skips only
// complete frames of the same settings, the claim callback decides which frames render, and
// overlapped writes change no pixel and report a frame only once it is on disk.
#include "renderer/render/sequence_renderer.h"

#include <gtest/gtest.h>

#include <fmt/format.h>
#include <atomic>
#include <filesystem>
#include <set>

#include "renderer/core/error.h"
#include "renderer/image/image_reader.h"
#include "renderer/render/frame_poses.h"
#include "renderer/render/render_key.h"
#include "tests/unit/image/temp_dir.h"
#include "tests/unit/render/render_test_support.h"

namespace versor {
namespace {

// Two shapes turning and moving differently, and a camera sliding, over frames 0-10. Float
// pixels, so images compare exactly.
std::string animatedScene(const std::string& outputPath) {
    return fmt::format(R"({{
  "animation": {{"first_frame": 0, "last_frame": 10}},
  "camera": {{"position": {{"start": [0, 1, 5], "end": [1, 1.5, 5]}}, "look_at": [0, 0.5, 0]}},
  "film": {{"resolution": [24, 16], "spp": 4}},
  "output": {{"path": "{}", "pixel_type": "float"}},
  "render": {{"seed": 5, "frozen_noise": true}},
  "materials": {{"white": {{"type": "diffuse"}}, "red": {{"type": "diffuse", "albedo": [0.8, 0.1, 0.1]}}}},
  "objects": [
    {{"name": "floor", "shape": "rectangle", "material": "white", "scale": 6}},
    {{"name": "box", "shape": "box", "material": "red", "translation": [0, 0.5, 0],
      "spin": {{"axis": [0.3, 1, 0], "turns": 1.5}}}},
    {{"name": "ball", "shape": "sphere", "material": "white", "scale": 0.3, "interpolation": "squad",
      "keyframes": [{{"frame": 0, "translation": [-1, 0.3, 0], "rotation": [0, 0, 0, 1]}},
                    {{"frame": 5, "translation": [-1, 1.3, 0.5], "rotation": {{"axis": [1, 0, 0], "angle": 100}}}},
                    {{"frame": 10, "translation": [-1, 0.3, 1]}}]}}
  ],
  "environment": {{"color": [0.6, 0.7, 0.8]}}
}})",
                       outputPath);
}

std::string vec(const Vec3& v) { return fmt::format("[{:.17g}, {:.17g}, {:.17g}]", v.x, v.y, v.z); }
std::string quat(const Quaternion& q) {
    return fmt::format("[{:.17g}, {:.17g}, {:.17g}, {:.17g}]", q.x, q.y, q.z, q.w);
}
std::string placement(const Pose& pose) {
    return fmt::format(R"("translation": {}, "rotation": {}, "scale": {})", vec(pose.parts.translation),
                       quat(pose.parts.rotation), vec(pose.parts.scale));
}

TEST(SequenceRenderer, AFrameOfAnAnimationIsTheStillOfItsPose) {
    test::TempDir dir;
    const Scene animated = test::sceneFromJson(animatedScene(dir.file("anim.####.exr")));
    constexpr std::int32_t kFrame = 7;
    SequenceOptions options;
    options.frames = {kFrame};
    const SequenceResult result = renderSequence(animated, options);
    ASSERT_EQ(result.frames.size(), 1u);
    EXPECT_EQ(result.frames[0].exrPath, dir.file("anim.0007.exr"));

    // The same scene written as a still, every object and the camera at frame 7's pose.
    const FramePoses poses = posesAt(animated, kFrame);
    const std::string still =
        fmt::format(R"({{
  "camera": {{"position": {}, "rotation": {}}},
  "film": {{"resolution": [24, 16], "spp": 4}},
  "output": {{"path": "{}", "pixel_type": "float"}},
  "render": {{"seed": 5}},
  "materials": {{"white": {{"type": "diffuse"}}, "red": {{"type": "diffuse", "albedo": [0.8, 0.1, 0.1]}}}},
  "objects": [
    {{"name": "floor", "shape": "rectangle", "material": "white", {}}},
    {{"name": "box", "shape": "box", "material": "red", {}}},
    {{"name": "ball", "shape": "sphere", "material": "white", {}}}
  ],
  "environment": {{"color": [0.6, 0.7, 0.8]}}
}})",
                    vec(poses.camera.parts.translation), quat(poses.camera.parts.rotation), dir.file("still.exr"),
                    placement(poses.objects[0]), placement(poses.objects[1]), placement(poses.objects[2]));
    renderSequence(test::sceneFromJson(still), {});

    const Image a = readImage(dir.file("anim.0007.exr"));
    const Image b = readImage(dir.file("still.exr"));
    ASSERT_EQ(a.data().size(), b.data().size());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < a.data().size(); ++i) differing += a.data()[i] != b.data()[i];
    EXPECT_EQ(differing, 0u) << "of " << a.data().size() << " values";
    // And the frame is not trivially the same as another one.
    options.frames = {2};
    renderSequence(animated, options);
    const Image other = readImage(dir.file("anim.0002.exr"));
    std::size_t changed = 0;
    for (std::size_t i = 0; i < a.data().size(); ++i) changed += a.data()[i] != other.data()[i];
    EXPECT_GT(changed, a.data().size() / 10);
}

TEST(SequenceRenderer, BuildsEachMeshOnceForTheWholeSequence) {
    test::TempDir dir;
    const Scene scene = test::sceneFromJson(animatedScene(dir.file("f.##.exr")));
    const SequenceResult result = renderSequence(scene, {});
    ASSERT_EQ(result.frames.size(), 11u);
    for (const FrameOutcome& frame : result.frames)
        EXPECT_TRUE(std::filesystem::exists(frame.exrPath)) << frame.exrPath;
    EXPECT_EQ(result.frames.back().exrPath, dir.file("f.10.exr"));
    // Three distinct shapes: three BVHs, not 33.
    EXPECT_EQ(scene.meshes.size(), 3u);
    EXPECT_EQ(result.meshBuilds, 3u);
}

TEST(SequenceRenderer, ResumeSkipsOnlyCompleteFramesOfTheSameSettings) {
    test::TempDir dir;
    Scene scene = test::sceneFromJson(animatedScene(dir.file("f.####.exr")));
    SequenceOptions options;
    options.frames = {1, 2, 3};
    renderSequence(scene, options);
    // Frame 2 is cut short, as by a crash of another program writing it.
    std::filesystem::resize_file(dir.file("f.0002.exr"), 200);
    options.resume = true;
    SequenceResult result = renderSequence(scene, options);
    ASSERT_EQ(result.frames.size(), 3u);
    EXPECT_TRUE(result.frames[0].skipped);
    EXPECT_FALSE(result.frames[1].skipped);
    EXPECT_TRUE(result.frames[2].skipped);
    EXPECT_NO_THROW(readImage(dir.file("f.0002.exr")));
    // Other settings make every frame stale; nothing is built when all are complete.
    scene.output.samplesPerPixel = 2;
    result = renderSequence(scene, options);
    for (const FrameOutcome& frame : result.frames) EXPECT_FALSE(frame.skipped) << frame.frame;
    result = renderSequence(scene, options);
    for (const FrameOutcome& frame : result.frames) EXPECT_TRUE(frame.skipped) << frame.frame;
    EXPECT_EQ(result.meshBuilds, 0u);
}

TEST(SequenceRenderer, EachFrameHasItsOwnNoiseUnlessFrozen) {
    test::TempDir dir;
    // The same static scene at two frames: identical images only when the noise is frozen.
    const auto sameImage = [&](bool frozen) {
        Scene scene = test::sceneFromJson(animatedScene(dir.file(frozen ? "frozen.#.exr" : "own.#.exr")));
        scene.render.frozenNoise = frozen;
        for (SceneObject& object : scene.objects)
            object.worldFromObject = AnimatedTransform::constant(object.worldFromObject.at(0));
        scene.camera.worldFromCamera = AnimatedTransform::constant(scene.camera.worldFromCamera.at(0));
        SequenceOptions options;
        options.frames = {3, 4};
        const SequenceResult result = renderSequence(scene, options);
        const Image a = readImage(result.frames[0].exrPath), b = readImage(result.frames[1].exrPath);
        return std::equal(a.data().begin(), a.data().end(), b.data().begin());
    };
    EXPECT_TRUE(sameImage(true));
    EXPECT_FALSE(sameImage(false));
}

TEST(SequenceRenderer, TheClaimCallbackDecidesWhichFramesRender) {
    test::TempDir dir;
    const Scene scene = test::sceneFromJson(animatedScene(dir.file("f.####.exr")));
    struct Call {
        std::int32_t frame;
        std::string path, key;
    };
    std::vector<Call> calls;
    SequenceOptions options;
    options.frames = {1, 2, 3};
    SequenceCallbacks callbacks;
    callbacks.claim = [&](std::int32_t frame, const std::string& path, const std::string& key) {
        calls.push_back({frame, path, key});
        return frame == 1   ? ClaimDecision::LeftToOther
               : frame == 2 ? ClaimDecision::AlreadyComplete
                            : ClaimDecision::Render;
    };
    std::vector<std::int32_t> finished;
    callbacks.frameFinished = [&](const FrameOutcome& outcome, std::size_t, std::size_t) {
        finished.push_back(outcome.frame);
    };
    const SequenceResult result = renderSequence(scene, options, callbacks);

    ASSERT_EQ(calls.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(calls[i].frame, options.frames[i]);
        EXPECT_EQ(calls[i].path, dir.file(fmt::format("f.{:04d}.exr", options.frames[i])));
        EXPECT_EQ(calls[i].key, renderKey(scene, options.frames[i]));
    }
    EXPECT_EQ(finished, options.frames) << "every frame is reported, whatever was decided";
    ASSERT_EQ(result.frames.size(), 3u);
    EXPECT_TRUE(result.frames[0].leftToOther);
    EXPECT_FALSE(result.frames[0].skipped);
    EXPECT_TRUE(result.frames[1].skipped);
    EXPECT_FALSE(result.frames[1].leftToOther);
    EXPECT_FALSE(result.frames[2].skipped || result.frames[2].leftToOther);
    EXPECT_GT(result.frames[2].statistics.samples, 0u);
    EXPECT_FALSE(std::filesystem::exists(dir.file("f.0001.exr")));
    EXPECT_FALSE(std::filesystem::exists(dir.file("f.0002.exr")));
    EXPECT_TRUE(std::filesystem::exists(dir.file("f.0003.exr")));
}

TEST(SequenceRenderer, TheClaimCallbackIsNotAskedForFramesResumeSkips) {
    test::TempDir dir;
    const Scene scene = test::sceneFromJson(animatedScene(dir.file("f.####.exr")));
    SequenceOptions options;
    options.frames = {4, 5};
    renderSequence(scene, options);
    options.resume = true;
    int asked = 0;
    SequenceCallbacks callbacks;
    callbacks.claim = [&](std::int32_t, const std::string&, const std::string&) {
        ++asked;
        return ClaimDecision::Render;
    };
    const SequenceResult result = renderSequence(scene, options, callbacks);
    EXPECT_EQ(asked, 0);
    EXPECT_TRUE(result.frames[0].skipped && result.frames[1].skipped);
    EXPECT_EQ(result.meshBuilds, 0u);
    // Frames all left to others build nothing either.
    options.resume = false;
    callbacks.claim = [](std::int32_t, const std::string&, const std::string&) { return ClaimDecision::LeftToOther; };
    EXPECT_EQ(renderSequence(scene, options, callbacks).meshBuilds, 0u);
}

TEST(SequenceRenderer, AnErrorFromTheClaimCallbackStopsTheSequence) {
    test::TempDir dir;
    const Scene scene = test::sceneFromJson(animatedScene(dir.file("f.####.exr")));
    SequenceOptions options;
    options.frames = {1, 2};
    SequenceCallbacks callbacks;
    callbacks.claim = [](std::int32_t frame, const std::string& path, const std::string&) {
        if (frame == 2) throw IoError(path, "cannot create the claim");
        return ClaimDecision::Render;
    };
    EXPECT_THROW(renderSequence(scene, options, callbacks), IoError);
    EXPECT_TRUE(std::filesystem::exists(dir.file("f.0001.exr")));
    EXPECT_FALSE(std::filesystem::exists(dir.file("f.0002.exr")));
}

TEST(SequenceRenderer, OverlappedWritesGiveTheSameFramesReportedInOrderOnceOnDisk) {
    test::TempDir dir;
    const Scene serial = test::sceneFromJson(animatedScene(dir.file("serial.####.exr")));
    Scene overlapped = test::sceneFromJson(animatedScene(dir.file("overlap.####.exr")));
    SequenceOptions options;
    options.frames = {2, 3, 4};
    renderSequence(serial, options);
    options.overlapFrameWrites = true;
    std::vector<std::int32_t> finished;
    std::vector<std::string> events;
    SequenceCallbacks callbacks;
    callbacks.frameStarted = [&](std::int32_t frame, std::size_t, std::size_t) {
        events.push_back(fmt::format("start {}", frame));
    };
    callbacks.frameFinished = [&](const FrameOutcome& outcome, std::size_t index, std::size_t) {
        finished.push_back(outcome.frame);
        events.push_back(fmt::format("finish {}", outcome.frame));
        EXPECT_EQ(index + 2, std::size_t(outcome.frame));
        EXPECT_TRUE(readImage(outcome.exrPath).width() > 0) << "reported before it is on disk: " << outcome.exrPath;
    };
    const SequenceResult result = renderSequence(overlapped, options, callbacks);
    EXPECT_EQ(finished, options.frames);
    // Each frame's commit runs while the next one starts; the last is waited for at the end.
    EXPECT_EQ(events, (std::vector<std::string>{"start 2", "start 3", "finish 2", "start 4", "finish 3", "finish 4"}));
    ASSERT_EQ(result.frames.size(), 3u);
    for (const std::int32_t frame : options.frames) {
        const Image a = readImage(dir.file(fmt::format("serial.{:04d}.exr", frame)));
        const Image b = readImage(dir.file(fmt::format("overlap.{:04d}.exr", frame)));
        ASSERT_EQ(a.data().size(), b.data().size());
        EXPECT_TRUE(std::equal(a.data().begin(), a.data().end(), b.data().begin())) << "frame " << frame;
    }
}

TEST(SequenceRenderer, AFailedWriteWithACommitInFlightIsThatFramesErrorAndLeavesNothingBehind) {
    test::TempDir dir;
    const Scene scene = test::sceneFromJson(animatedScene(dir.file("f.####.exr")));
    // A folder where frame 2's file goes, made once the paths were checked up front: its write
    // is refused while frame 1's commit is in flight; frame 1 is still written and reported,
    // nothing of frame 2 is left, and frame 3 never renders.
    SequenceOptions options;
    options.frames = {1, 2, 3};
    options.overlapFrameWrites = true;
    std::vector<std::int32_t> finished;
    SequenceCallbacks callbacks;
    callbacks.frameStarted = [&](std::int32_t frame, std::size_t, std::size_t) {
        if (frame == 2) std::filesystem::create_directories(dir.path() / "f.0002.exr" / "in-the-way");
    };
    callbacks.frameFinished = [&](const FrameOutcome& outcome, std::size_t, std::size_t) {
        finished.push_back(outcome.frame);
    };
    try {
        renderSequence(scene, options, callbacks);
        FAIL() << "the failed commit was not reported";
    } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find("f.0002.exr"), std::string::npos) << e.what();
    }
    EXPECT_EQ(finished, (std::vector<std::int32_t>{1}));
    EXPECT_TRUE(std::filesystem::exists(dir.file("f.0001.exr")));
    EXPECT_FALSE(std::filesystem::exists(dir.file("f.0003.exr")));
    EXPECT_EQ(test::TempDir::list(dir.path()), (std::set<std::string>{"f.0001.exr", "f.0002.exr"}))
        << "no temporary file is left";
}

TEST(SequenceRenderer, CancellingWithAnOverlappedCommitStillWritesAndReportsThatFrame) {
    test::TempDir dir;
    const Scene scene = test::sceneFromJson(animatedScene(dir.file("f.####.exr")));
    std::atomic<bool> cancel{false};
    SequenceOptions options;
    options.frames = {1, 2, 3};
    options.overlapFrameWrites = true;
    std::vector<std::int32_t> finished;
    SequenceCallbacks callbacks;
    callbacks.cancel = &cancel;
    callbacks.frameStarted = [&](std::int32_t frame, std::size_t, std::size_t) { cancel = frame == 2; };
    callbacks.frameFinished = [&](const FrameOutcome& outcome, std::size_t, std::size_t) {
        finished.push_back(outcome.frame);
    };
    const SequenceResult result = renderSequence(scene, options, callbacks);
    EXPECT_TRUE(result.cancelled);
    EXPECT_EQ(finished, (std::vector<std::int32_t>{1}));
    EXPECT_EQ(test::TempDir::list(dir.path()), (std::set<std::string>{"f.0001.exr"}));
}

}  // namespace
}  // namespace versor
