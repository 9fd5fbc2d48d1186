// Adaptive sampling in whole renders: where it stops, that it draws the numbers a fixed-spp
// render draws, and that the thread count does not change it.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tests/unit/render/render_test_support.h"

namespace versor {
namespace {

using test::renderImage;
using test::sceneFromJson;

// An emitter seen directly on the left of the frame and through a slab of rough glass on the
// right, over a dark floor: the direct view has no noise at all, the glass a lot.
std::string emitterBehindGlass(const std::string& film) {
    return R"({
      "camera": {"position": [0, 0, 4], "look_at": [0, 0, 0], "fov": 30},
      "film": )" +
           film + R"(,
      "output": {"aovs": ["variance"]},
      "materials": {"lamp": {"type": "emissive", "radiance": [2, 2, 2]},
                    "frosted": {"type": "principled", "base_color": [1, 1, 1], "transmission": 1,
                                "roughness": 0.35, "ior": 1.5}},
      "objects": [{"shape": "rectangle", "material": "lamp", "translation": [0, 0, -1],
                   "rotation": {"euler": [90, 0, 0]}, "scale": 6},
                  {"shape": "box", "material": "frosted", "translation": [0.75, 0, 0],
                   "scale": [1.5, 3, 0.2]}],
      "environment": {"color": [0, 0, 0]}
    })";
}

double at(const Image& image, int x, int y, const char* channel) { return image.at(x, y, image.channelIndex(channel)); }

// A floor filling the frame, lit by a glowing ball behind the camera and a sky: every pixel
// is noisy.
std::string litFloor(const std::string& film) {
    return R"({
      "camera": {"position": [0, 3, 0.5], "look_at": [0, 0, 0]},
      "film": )" +
           film + R"(,
      "output": {"aovs": ["variance"]},
      "materials": {"white": {"type": "diffuse", "albedo": [0.7, 0.7, 0.7]},
                    "lamp": {"type": "emissive", "radiance": [8, 8, 8]}},
      "objects": [{"shape": "rectangle", "material": "white", "scale": 20},
                  {"shape": "sphere", "material": "lamp", "translation": [0, 2, 2], "scale": 0.3}],
      "environment": {"color": [0.1, 0.1, 0.2]}
    })";
}

TEST(AdaptiveRender, RoundsDrawTheNumbersOfAFixedSppRender) {
    // A threshold no pixel reaches: every pixel takes all 40 samples in rounds of 16, 32, 40,
    // and the image is the fixed-spp one bit for bit.
    const Image adaptive =
        renderImage(sceneFromJson(litFloor(R"({"resolution": [24, 16], "spp": 40, "noise_threshold": 1e-9})")));
    const Image fixed = renderImage(sceneFromJson(litFloor(R"({"resolution": [24, 16], "spp": 40})")));
    ASSERT_EQ(adaptive.channelNames().back(), "spp");
    for (int y = 0; y < fixed.height(); ++y)
        for (int x = 0; x < fixed.width(); ++x) {
            EXPECT_EQ(at(adaptive, x, y, "spp"), 40.0) << x << ", " << y;
            for (const char* channel : {"R", "G", "B", "A", "variance.R", "variance.G", "variance.B"})
                ASSERT_EQ(at(adaptive, x, y, channel), at(fixed, x, y, channel)) << channel << " " << x << ", " << y;
        }
}

TEST(AdaptiveRender, OneAndTwoThreadsGiveBitIdenticalImages) {
    const Scene scene =
        sceneFromJson(emitterBehindGlass(R"({"resolution": [40, 24], "spp": 256, "noise_threshold": 0.05})"));
    const Image one = renderImage(scene, 1);
    EXPECT_EQ(one, renderImage(scene, 2));
    // And the pixels did stop at different counts, or the test would prove nothing.
    double fewest = 1e9, most = 0;
    for (int y = 0; y < one.height(); ++y)
        for (int x = 0; x < one.width(); ++x) {
            fewest = std::min(fewest, at(one, x, y, "spp"));
            most = std::max(most, at(one, x, y, "spp"));
        }
    EXPECT_EQ(fewest, 16.0);
    EXPECT_GT(most, 64.0);
}

TEST(AdaptiveRender, StopsAtTheThresholdAndNotEarlier) {
    constexpr double kThreshold = 0.03;
    constexpr double kReferenceSamples = 4096;
    const Image adaptive = renderImage(
        sceneFromJson(emitterBehindGlass(R"({"resolution": [24, 16], "spp": 4096, "noise_threshold": 0.03})")));
    const Image reference = renderImage(sceneFromJson(emitterBehindGlass(R"({"resolution": [24, 16], "spp": 4096})")));
    // Behind the glass (the right half of the frame, off its edges), per pixel: the relative
    // standard error its samples have, from the reference's variance of one sample (s^2 of 4096
    // samples, a known variance) over the count the pixel stopped at; its actual error against
    // the reference; and the samples it took.
    double expectedSquared = 0, actualSquared = 0, samples = 0;
    int pixels = 0;
    for (int y = 3; y < 13; ++y)
        for (int x = 14; x < 22; ++x) {
            const double r = at(reference, x, y, "R"), n = at(adaptive, x, y, "spp");
            expectedSquared += at(reference, x, y, "variance.R") * kReferenceSamples / n / (r * r);
            const double actual = (at(adaptive, x, y, "R") - r) / r;
            actualSquared += actual * actual;
            samples += n;
            ++pixels;
        }
    // Stopped at the threshold: the standard error its samples have is the threshold, within
    // what a pooled estimate of 27 squares and rounds that double leave (stopped at the minimum of
    // 16, it would be several times the threshold; never stopped, a third of it).
    const double expected = std::sqrt(expectedSquared / pixels);
    EXPECT_GT(expected, 0.8 * kThreshold);
    EXPECT_LT(expected, 1.2 * kThreshold);
    // Not earlier: the error it has against the reference is no larger (the sampler's
    // stratification makes it smaller still).
    EXPECT_LT(std::sqrt(actualSquared / pixels), kThreshold);
    EXPECT_LT(samples / pixels, 1024.0);
    // The emitter seen directly has no noise: its pixels stop at the minimum.
    EXPECT_EQ(at(adaptive, 3, 8, "spp"), 16.0);
}

TEST(AdaptiveRender, ATimeLimitedFrameIsTheFrameOfTheSamplesItReached) {
    // A limit no round after the first fits: the frame stops at the first round's 16 samples and
    // is the 16-spp frame bit for bit, with or without a threshold.
    for (const char* threshold : {"", R"(, "noise_threshold": 0.01)"}) {
        const Scene scene =
            sceneFromJson(litFloor(std::string(R"({"resolution": [24, 16], "spp": 256)") + threshold + "}"));
        const RenderWorld world(scene);
        FrameRenderOptions options = frameOptions(scene);
        options.timeLimitSeconds = 1e-9;
        const std::optional<RenderedFrame> limited = renderFrame(world, makeCamera(scene), options);
        ASSERT_TRUE(limited);
        EXPECT_TRUE(limited->statistics.timeLimited) << threshold;
        EXPECT_EQ(limited->statistics.samplesPerPixel, 16) << threshold;
        Scene reached = scene;
        reached.output.samplesPerPixel = 16;
        EXPECT_EQ(limited->film.toImage(), renderImage(reached)) << threshold;
    }
    // A limit that is not reached leaves the frame as it is.
    const Scene scene = sceneFromJson(litFloor(R"({"resolution": [24, 16], "spp": 20})"));
    FrameRenderOptions options = frameOptions(scene);
    options.timeLimitSeconds = 3600;
    const std::optional<RenderedFrame> unlimited = renderFrame(RenderWorld(scene), makeCamera(scene), options);
    ASSERT_TRUE(unlimited);
    EXPECT_FALSE(unlimited->statistics.timeLimited);
    EXPECT_EQ(unlimited->statistics.samplesPerPixel, 20);
    EXPECT_EQ(unlimited->film.toImage(), renderImage(scene));
}

}  // namespace
}  // namespace versor
