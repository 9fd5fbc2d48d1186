// SceneOverrides (renderer/scene/scene_overrides.h, tested here with the batch that needs it):
// the checks and messages of every override, precedence of a job's own overrides over the
// command line's, and their canonical text.
#include "renderer/scene/scene_overrides.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "renderer/core/error.h"

namespace versor {
namespace {

std::string messageOf(const std::function<void()>& action) {
    try {
        action();
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(SceneOverrides, ParseResolutionAcceptsWidthByHeightOnly) {
    EXPECT_EQ(parseResolution("640x480"), (Resolution{640, 480}));
    EXPECT_EQ(parseResolution("8X4"), (Resolution{8, 4}));
    EXPECT_EQ(parseResolution("65536x1"), (Resolution{65536, 1}));
    for (const char* bad :
         {"0x5", "5x0", "12", "8x", "-4x4", "8x4x2", "8x4.5", " 8x4", "100000x1", "70000x1", "", "+8x4", "08x4"})
        EXPECT_THROW(parseResolution(bad), Error) << bad;
    EXPECT_EQ(messageOf([] { parseResolution("8x"); }),
              "--resolution: expected WIDTHxHEIGHT such as 640x480, each side 1 to 65536, found \"8x\"");
}

TEST(SceneOverrides, SetOverrideChecksEachValueAndNamesThePlace) {
    SceneOverrides overrides;
    EXPECT_TRUE(setOverride(overrides, "--spp", "16"));
    EXPECT_TRUE(setOverride(overrides, "--resolution", "32x24"));
    EXPECT_TRUE(setOverride(overrides, "--seed", "18446744073709551615"));
    EXPECT_TRUE(setOverride(overrides, "--max-depth", "0"));
    EXPECT_TRUE(setOverride(overrides, "--threads", "2"));
    EXPECT_TRUE(setOverride(overrides, "-o", "out/x.####.exr"));
    EXPECT_TRUE(setOverride(overrides, "--frame", "-3"));
    EXPECT_EQ(*overrides.samplesPerPixel, 16);
    EXPECT_EQ(*overrides.resolution, (Resolution{32, 24}));
    EXPECT_EQ(*overrides.seed, 18446744073709551615ULL);
    EXPECT_EQ(*overrides.maxDepth, 0);
    EXPECT_EQ(*overrides.frames, "-3");
    EXPECT_FALSE(setOverride(overrides, "--sp", "16"));

    EXPECT_EQ(messageOf([&] { setOverride(overrides, "--spp", "0", "jobs.txt:3: "); }),
              "jobs.txt:3: --spp: expected an integer from 1 to 16777216, found \"0\"");
    EXPECT_EQ(messageOf([&] { setOverride(overrides, "--threads", "-1"); }),
              "--threads: expected an integer from 0 to 4096, found \"-1\"");
    EXPECT_EQ(messageOf([&] { setOverride(overrides, "--seed", "banana"); }).substr(0, 31),
              "--seed: expected an integer fro");
    EXPECT_NE(messageOf([&] {
                  setOverride(overrides, "--frames", "2-1", "jobs.txt:4: ");
              }).find("jobs.txt:4: --frames \"2-1\""),
              std::string::npos);
    EXPECT_NE(
        messageOf([&] { setOverride(overrides, "--resolution", "8", "j:1: "); }).find("j:1: --resolution: expected"),
        std::string::npos);
}

TEST(SceneOverrides, ViewAndExposureAreCheckedAppliedAndWritten) {
    SceneOverrides overrides;
    EXPECT_TRUE(setOverride(overrides, "--view", "standard"));
    EXPECT_TRUE(setOverride(overrides, "--exposure", "-1.5"));
    EXPECT_TRUE(setOverride(overrides, "-o", "out/x.####.png"));
    EXPECT_EQ(overrides.toString(), "--output \"out/x.####.png\" --view standard --exposure -1.5");
    Scene scene;
    overrides.applyTo(scene);
    EXPECT_EQ(scene.output.display.view, DisplayView::Standard);
    EXPECT_EQ(scene.output.display.exposure, -1.5);
    EXPECT_EQ(messageOf([&] { setOverride(overrides, "--view", "filmc", "jobs.txt:2: "); }),
              "jobs.txt:2: --view: no view \"filmc\"; did you mean \"filmic\"?");
    EXPECT_EQ(messageOf([&] { setOverride(overrides, "--view", "log"); }),
              "--view: no view \"log\"; expected one of \"standard\", \"filmic\"");
    for (const char* bad : {"nan", "inf", "-inf", "65", "1e3", "", "1x", " 1"})
        EXPECT_EQ(messageOf([&] { setOverride(overrides, "--exposure", bad); }),
                  fmt::format("--exposure: expected a number of stops from -64 to 64, found \"{}\"", bad))
            << bad;
    EXPECT_EQ(parseExposure("64"), 64.0);
}

TEST(SceneOverrides, AdaptiveSamplingIsCheckedAppliedAndWritten) {
    SceneOverrides overrides;
    EXPECT_TRUE(setOverride(overrides, "--noise-threshold", "0.02"));
    EXPECT_TRUE(setOverride(overrides, "--min-spp", "8"));
    EXPECT_TRUE(setOverride(overrides, "--spp", "64"));
    EXPECT_EQ(overrides.toString(), "--spp 64 --noise-threshold 0.02 --min-spp 8");
    Scene scene;
    overrides.applyTo(scene);
    EXPECT_EQ(scene.output.adaptive.noiseThreshold, 0.02);
    EXPECT_EQ(scene.output.adaptive.minSamples(scene.output.samplesPerPixel), 8);
    for (const char* bad : {"0", "-0.1", "nan", "inf", "1.5", "", "2%", " 0.1"})
        EXPECT_EQ(messageOf([&] { setOverride(overrides, "--noise-threshold", bad, "jobs.txt:4: "); }),
                  fmt::format("jobs.txt:4: --noise-threshold: expected a relative standard error above 0 and at most "
                              "1, such as 0.02, found \"{}\"",
                              bad))
            << bad;
    EXPECT_EQ(parseNoiseThreshold("1"), 1.0);
    EXPECT_TRUE(setOverride(overrides, "--time-limit", "90.5"));
    EXPECT_EQ(overrides.toString(), "--spp 64 --noise-threshold 0.02 --min-spp 8 --time-limit 90.5");
    overrides.applyTo(scene);
    EXPECT_EQ(scene.render.timeLimitSeconds, 90.5);
    for (const char* bad : {"0", "-1", "nan", "inf", "1e9", "10s", ""})
        EXPECT_EQ(
            messageOf([&] { setOverride(overrides, "--time-limit", bad); }),
            fmt::format("--time-limit: expected seconds above 0 and at most 31622400, such as 600, found \"{}\"", bad))
            << bad;
    EXPECT_EQ(messageOf([&] { setOverride(overrides, "--min-spp", "0"); }),
              "--min-spp: expected an integer from 1 to 16777216, found \"0\"");
    overrides.checkSampleCounts();
    setOverride(overrides, "--min-spp", "65");
    EXPECT_EQ(messageOf([&] { overrides.checkSampleCounts("jobs.txt:4: "); }),
              "jobs.txt:4: --min-spp: expected at most --spp (64), the most samples a pixel takes, found 65");
    // A minimum above a scene's own spp (no --spp) is that spp.
    overrides.samplesPerPixel.reset();
    overrides.checkSampleCounts();
    Scene few;
    few.output.samplesPerPixel = 32;
    overrides.applyTo(few);
    EXPECT_EQ(few.output.adaptive.minSamples(few.output.samplesPerPixel), 32);
}

TEST(SceneOverrides, GltfChoicesAreCheckedAndGivenOnlyToGltfFiles) {
    SceneOverrides overrides;
    EXPECT_TRUE(setOverride(overrides, "--camera", "side"));
    EXPECT_TRUE(setOverride(overrides, "--fps", "12.5"));
    EXPECT_EQ(overrides.toString(), "--camera side --fps 12.5");
    const GltfChoices choices = overrides.gltfChoicesFor("shots/walk.GLB");
    EXPECT_EQ(choices.camera, "side");
    EXPECT_FALSE(choices.animation);
    EXPECT_EQ(choices.framesPerSecond, 12.5);
    // Without --fps, the glTF default.
    EXPECT_EQ(SceneOverrides{}.gltfChoicesFor("walk.gltf").framesPerSecond, GltfChoices{}.framesPerSecond);
    EXPECT_EQ(messageOf([&] { overrides.gltfChoicesFor("a.json", "jobs.txt:2: "); }),
              "jobs.txt:2: --camera applies to glTF files (.gltf, .glb), and a.json is a scene file");
    EXPECT_NO_THROW(SceneOverrides{}.gltfChoicesFor("a.json"));
    for (const char* bad : {"0", "-24", "nan", "inf", "20000", "", "24fps"})
        EXPECT_EQ(messageOf([&] { setOverride(overrides, "--fps", bad); }),
                  fmt::format("--fps: expected frames per second from 0.001 to 10000, such as 24, found \"{}\"", bad))
            << bad;
    EXPECT_EQ(parseFramesPerSecond("0.001"), 0.001);
    EXPECT_EQ(messageOf([&] { setOverride(overrides, "--gltf-scene", ""); }),
              "--gltf-scene: expected a name or an index in the glTF file, found nothing");
}

TEST(SceneOverrides, OptionsReadBackToTheSameOverrides) {
    SceneOverrides all;
    for (const auto& [option, value] :
         std::vector<std::pair<const char*, const char*>>{{"--frames", "1-24x2"},
                                                          {"--spp", "16"},
                                                          {"--noise-threshold", "0.0123456789"},
                                                          {"--min-spp", "2"},
                                                          {"--time-limit", "0.1"},
                                                          {"--resolution", "32x24"},
                                                          {"--threads", "3"},
                                                          {"--seed", "7"},
                                                          {"--max-depth", "5"},
                                                          {"-o", "out/a b.####.exr"},
                                                          {"--view", "standard"},
                                                          {"--exposure", "-1.5"},
                                                          {"--denoise", "temporal"},
                                                          {"--gltf-scene", "0"},
                                                          {"--camera", "side"},
                                                          {"--animation", "Walk cycle"},
                                                          {"--fps", "29.97"}})
        ASSERT_TRUE(setOverride(all, option, value)) << option;
    SceneOverrides read;
    for (const auto& [option, value] : all.options()) ASSERT_TRUE(setOverride(read, option, value)) << option;
    EXPECT_EQ(read, all);
    // Every field set is an option: one option per field.
    EXPECT_EQ(all.options().size(), 17u);
}

TEST(SceneOverrides, OwnFieldsWinOverDefaultsFieldByField) {
    SceneOverrides job, commandLine;
    job.samplesPerPixel = 16;
    job.frames = "1-4";
    commandLine.samplesPerPixel = 2;
    commandLine.seed = 9;
    job.camera = "side";
    commandLine.camera = "front";
    commandLine.framesPerSecond = 30;
    const SceneOverrides merged = job.over(commandLine);
    EXPECT_EQ(*merged.camera, "side");
    EXPECT_EQ(*merged.framesPerSecond, 30.0);
    EXPECT_EQ(*merged.samplesPerPixel, 16);
    EXPECT_EQ(*merged.seed, 9u);
    EXPECT_EQ(*merged.frames, "1-4");
    EXPECT_FALSE(merged.resolution);
    EXPECT_TRUE(SceneOverrides{}.empty());
    EXPECT_FALSE(merged.empty());
}

TEST(SceneOverrides, ApplyToReplacesOnlyTheSetFields) {
    Scene scene;
    scene.output.width = 640;
    scene.output.samplesPerPixel = 64;
    scene.render.seed = 1;
    SceneOverrides overrides;
    overrides.resolution = Resolution{8, 4};
    overrides.seed = 5;
    overrides.frames = "1";  // not applied: the caller resolves frames
    overrides.applyTo(scene);
    EXPECT_EQ(scene.output.width, 8);
    EXPECT_EQ(scene.output.height, 4);
    EXPECT_EQ(scene.output.samplesPerPixel, 64);
    EXPECT_EQ(scene.render.seed, 5u);
}

TEST(SceneOverrides, ToStringIsCanonicalAndQuotesOddValues) {
    SceneOverrides a, b;
    setOverride(a, "--spp", "16");
    setOverride(a, "--frames", "1-24x2");
    setOverride(b, "--frames", "1-24x2");
    setOverride(b, "--spp", "16");
    EXPECT_EQ(a.toString(), "--frames 1-24x2 --spp 16");
    EXPECT_EQ(a.toString(), b.toString());
    setOverride(a, "--output", "my renders/x.exr");
    EXPECT_EQ(a.toString(), "--frames 1-24x2 --spp 16 --output \"my renders/x.exr\"");
    EXPECT_EQ(SceneOverrides{}.toString(), "");
}

}  // namespace
}  // namespace versor
