#include "renderer/denoise/temporal_filter.h"

#include <array>
#include <functional>
#include <vector>

#include <gtest/gtest.h>

#include "renderer/core/error.h"

namespace versor {
namespace {

constexpr int kWidth = 24, kHeight = 8;
constexpr std::size_t kPixels = std::size_t(kWidth) * kHeight;

// A frame whose colour (every channel) is colour(x, y), with the remaining variance
// `variance` everywhere and every pixel moving by (dx, dy) per frame: its motion to the previous
// frame is -(dx, dy) and to the next +(dx, dy).
SequenceFrame frame(const std::function<float(int, int)>& colour, float variance, float dx = 0, float dy = 0) {
    SequenceFrame f;
    f.width = kWidth;
    f.height = kHeight;
    for (int c = 0; c < 3; ++c) {
        f.denoised.colour[c].resize(kPixels);
        f.denoised.variance[c].assign(kPixels, variance);
        for (int y = 0; y < kHeight; ++y)
            for (int x = 0; x < kWidth; ++x) f.denoised.colour[c][std::size_t(y * kWidth + x)] = colour(x, y);
    }
    f.motion.toPreviousX.assign(kPixels, -dx);
    f.motion.toPreviousY.assign(kPixels, -dy);
    f.motion.toNextX.assign(kPixels, dx);
    f.motion.toNextY.assign(kPixels, dy);
    return f;
}

std::vector<const SequenceFrame*> pointers(const std::vector<SequenceFrame>& frames) {
    std::vector<const SequenceFrame*> result;
    for (const SequenceFrame& f : frames) result.push_back(&f);
    return result;
}

float at(const RgbPlanes& planes, int x, int y) { return planes[0][std::size_t(y * kWidth + x)]; }

TEST(TemporalFilter, AFrameAloneKeepsItsColour) {
    const std::vector<SequenceFrame> frames = {frame([](int x, int y) { return 0.1f * float(x + y); }, 1e-3f)};
    EXPECT_EQ(temporalFilter(pointers(frames), 0), frames[0].denoised.colour);
}

TEST(TemporalFilter, AStillSequenceIsTheMeanOfFramesThatAgreeWithinTheirNoise) {
    // Offsets well within the standard deviation 0.1: every candidate gets the full weight, the
    // point the motion leads to (the pixel itself) and the 8 pixels around it, those inside.
    const std::array<float, 5> offsets = {0.004f, -0.002f, 0.003f, 0.001f, -0.001f};
    std::vector<SequenceFrame> frames;
    for (const float offset : offsets) frames.push_back(frame([&](int, int) { return 0.5f + offset; }, 1e-2f));
    const RgbPlanes result = temporalFilter(pointers(frames), 2);
    const float neighbours = 4 * 0.5f + (0.004f - 0.002f + 0.001f - 0.001f);
    for (int y = 0; y < kHeight; ++y) {
        for (int x = 0; x < kWidth; ++x) {
            const int inside = (x == 0 || x == kWidth - 1 ? 2 : 3) * (y == 0 || y == kHeight - 1 ? 2 : 3);
            EXPECT_NEAR(at(result, x, y), (0.503f + float(inside) * neighbours) / float(1 + 4 * inside), 1e-6f)
                << x << ", " << y;
        }
    }
}

TEST(TemporalFilter, FollowsTheMotionToTheSamePointOfTheSurface) {
    // Columns 0.1 apart (far beyond the noise) slide 2 pixels right per frame: only the motion
    // finds the column a pixel showed in the other frames, and there they agree within noise.
    const std::array<float, 5> offsets = {0.004f, -0.002f, 0.003f, 0.001f, -0.001f};
    std::vector<SequenceFrame> frames;
    for (int k = 0; k < 5; ++k)
        frames.push_back(frame([&](int x, int) { return 0.1f * float(x - 2 * (k - 2)) + offsets[std::size_t(k)]; },
                               1e-4f, 2.0f, 0.0f));
    const RgbPlanes result = temporalFilter(pointers(frames), 2);
    // Away from the edges that the frames two steps away leave out, the mean offset 0.001, not
    // the centre's own 0.003.
    for (int x = 6; x < kWidth - 6; ++x) EXPECT_NEAR(at(result, x, 4), 0.1f * float(x) + 0.001f, 2e-6f) << x;
    // At the left edge the frames before have no point (it was outside the image): the centre
    // and the frames after.
    EXPECT_NEAR(at(result, 0, 4), (0.003f + 0.001f - 0.001f) / 3.0f, 2e-6f);
}

TEST(TemporalFilter, APointWhoseWayBackDoesNotReturnGetsNoWeight) {
    // The centre says its pixels move 2 right, and the next frame shows them there (slid 2
    // right, within noise), but its pixels say they came from where they are (an occlusion):
    // that point is not used, nor the pixels at and around the centre's, which show other
    // columns (1 apart: weights that are exactly 0).
    std::vector<SequenceFrame> frames = {frame([](int x, int) { return float(x); }, 1e-4f, 2.0f, 0.0f),
                                         frame([](int x, int) { return float(x - 2) + 0.01f; }, 1e-4f)};
    EXPECT_EQ(temporalFilter(pointers(frames), 0), frames[0].denoised.colour);
    // With a way back that returns, it is.
    frames[1].motion.toPreviousX.assign(kPixels, -2.0f);
    EXPECT_NEAR(at(temporalFilter(pointers(frames), 0), 10, 4), 10.005f, 1e-5f);
}

TEST(TemporalFilter, ShadingThatStaysOnTheScreenIsFoundAtTheSamePixel) {
    // The surface slides 2 pixels right per frame, but what the pixels show stays where it is
    // (the shading of an object turning under still lights): the neighbour's same pixel, and
    // those above and below it in the same column, match within noise; the point the surface
    // moved to and the columns beside do not.
    const std::array<float, 2> offsets = {0.003f, 0.001f};
    std::vector<SequenceFrame> frames;
    for (const float offset : offsets)
        frames.push_back(frame([&](int x, int) { return 0.1f * float(x) + offset; }, 1e-4f, 2.0f, 0.0f));
    EXPECT_NEAR(at(temporalFilter(pointers(frames), 0), 10, 4), (1.003f + 3 * 1.001f) / 4, 1e-6f);
}

TEST(TemporalFilter, AChangeBeyondTheNoiseIsNotAveragedIn) {
    // A shadow that moves over a still surface: 10 standard deviations darker in the next frame.
    const std::vector<SequenceFrame> frames = {frame([](int, int) { return 0.5f; }, 1e-4f),
                                               frame([](int, int) { return 0.4f; }, 1e-4f)};
    EXPECT_NEAR(at(temporalFilter(pointers(frames), 0), 10, 4), 0.5f, 1e-9f);
}

TEST(TemporalFilter, FramesOfDifferentSizesAreAnError) {
    std::vector<SequenceFrame> frames = {frame([](int, int) { return 0.5f; }, 1e-2f),
                                         frame([](int, int) { return 0.5f; }, 1e-2f)};
    frames[1].width = kWidth / 2;
    frames[1].height = kHeight * 2;
    EXPECT_THROW(temporalFilter(pointers(frames), 0), Error);
}

}  // namespace
}  // namespace versor
