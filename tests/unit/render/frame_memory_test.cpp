#include "renderer/render/frame_memory.h"

#include <gtest/gtest.h>

#include "renderer/core/error.h"
#include "renderer/denoise/nfor_denoiser.h"
#include "renderer/denoise/sequence_denoiser.h"

namespace versor {
namespace {

OutputSettings sized(int width, int height) {
    OutputSettings output;
    output.width = width;
    output.height = height;
    return output;
}

TEST(FrameMemory, CountsTheFilmImageEncoderAndPreviewPerPixel) {
    OutputSettings output = sized(100, 10);
    EXPECT_EQ(frameMemoryBytes(output), 1000u * 64);  // film 40, image 4 x 4, halves 2 x 4
    output.aovs = {true, true, true, true};
    output.preview = true;
    // Film 40 + 3 x 24 + 12, 14 channels as float and half, RGBA8 preview.
    EXPECT_EQ(frameMemoryBytes(output), 1000u * (124 + 56 + 28 + 4));
    // A shadow catcher's sums: no channel, 44 bytes of film.
    output.aovs.shadowCatcher = true;
    EXPECT_EQ(frameMemoryBytes(output), 1000u * (124 + 44 + 56 + 28 + 4));
    // Adaptive sampling's half-set sums and count and active flag (29 bytes of film, 16 more for
    // the shadow catcher's), and the spp channel as float and half.
    output.adaptive.noiseThreshold = 0.01;
    EXPECT_EQ(frameMemoryBytes(output), 1000u * (124 + 44 + 45 + 60 + 30 + 4));
    // 65536 x 65536 does not overflow: 256 GiB.
    EXPECT_EQ(frameMemoryBytes(sized(65536, 65536)), std::uint64_t(64) << 32);
}

TEST(FrameMemory, CountsTheMotionAovsSumsAndChannels) {
    OutputSettings output = sized(100, 10);
    output.aovs.motion = true;
    // Two double Vec2 sums, to the previous frame and to the next, and a 32-bit hit count (36
    // bytes of film), four channels (motion.X/Y, motionNext.X/Y) as float and half.
    EXPECT_EQ(frameMemoryBytes(output), 1000u * (64 + 36 + 4 * 4 + 4 * 2));
    // Every AOV (scenes/README.md's "about 275 with all of them"): film 40 + 3 x 24 + 12 + 36,
    // 19 channels as float and half.
    output.aovs = {
        .albedo = true, .normal = true, .depth = true, .variance = true, .sampleCount = true, .motion = true};
    EXPECT_EQ(frameMemoryBytes(output), 1000u * (160 + 76 + 38));
}

TEST(FrameMemory, CountsWhatTheDenoiserKeepsAndNeeds) {
    OutputSettings output = sized(100, 10);
    output.denoise = DenoiseMode::EachFrame;
    // Film: 40 + albedo, normal, variance 3 x 24 + depth 12 + the first half's sum and count 28.
    // Channels: R, G, B, A, albedo, normal, Z, variance and the two halves, 20; the denoiser's
    // planes, and the denoised image with noisy.R/G/B, 23 floats.
    EXPECT_EQ(frameMemoryBytes(output), 1000u * (152 + 4 * 20 + 2 * 20 + kDenoiserBytesPerPixel + 4 * 23));
}

TEST(FrameMemory, CountsTheTemporalPassOverTheFiles) {
    OutputSettings output = sized(100, 10);
    output.denoise = DenoiseMode::Temporal;
    // The pass holds five frames of 27 channels (the 20 above, the motion's 4, noisy.R/G/B),
    // more than rendering one frame takes: it is the figure.
    EXPECT_EQ(frameMemoryBytes(output), 1000u * sequenceDenoiseBytesPerPixel(27));
    EXPECT_GT(frameMemoryBytes(output), 1000u * (152 + 36 + 4 * 24 + 2 * 24 + kDenoiserBytesPerPixel + 4 * 27));
}

// 65536x65536 used to be a std::bad_alloc reaching std::terminate.
TEST(FrameMemory, AFrameLargerThanTheMemoryAvailableIsAnErrorSayingBoth) {
    EXPECT_NO_THROW(checkFrameMemory(sized(64, 64), std::uint64_t(64) * 64 * 64));
    try {
        checkFrameMemory(sized(65536, 65536), std::uint64_t(8) << 30);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(
            std::string(e.what()),
            "a 65536x65536 frame needs about 256.0 GiB of memory (the film, its AOVs, the image and the encoder's "
            "buffers), and 8.0 GiB is available; render it smaller (--resolution) or with fewer AOVs");
    }
}

}  // namespace
}  // namespace versor
