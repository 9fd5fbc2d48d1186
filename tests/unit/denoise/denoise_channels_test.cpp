#include "renderer/denoise/denoise_channels.h"

#include <gtest/gtest.h>

#include "renderer/core/error.h"
#include "renderer/denoise/nfor_denoiser.h"
#include "renderer/image/noisy_colour.h"

namespace versor {
namespace {

Image frameWithDenoiseChannels() {
    std::vector<std::string> names = {"R", "G", "B", "A"};
    for (const std::string& name : denoiseInputChannels()) names.push_back(name);
    Image image(12, 10, names);
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            for (int c = 0; c < image.channelCount(); ++c)
                image.at(x, y, c) = float((x * 7 + y * 3 + c * 5) % 11) * 0.1f;
    return image;
}

TEST(DenoiseChannels, NameWhatAFrameLacks) {
    const Image image(4, 4, {"R", "G", "B", "A", "albedo.R", "albedo.G", "albedo.B"});
    const std::vector<std::string> missing = missingDenoiseChannels(image);
    EXPECT_EQ(missing.front(), "halfA.R");
    EXPECT_EQ(missing.back(), "Z");
    EXPECT_EQ(std::find(missing.begin(), missing.end(), "albedo.R"), missing.end());
    try {
        denoiseInputOf(image, 0);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("no halfA.R, halfA.G"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("--denoise"), std::string::npos) << e.what();
    }
}

TEST(DenoiseChannels, KeepTheRenderedColourAsNoisyAfterAlpha) {
    const Image image = frameWithDenoiseChannels();
    RgbPlanes denoised;
    for (Plane& plane : denoised) plane.assign(120, 0.5f);
    const Image result = withDenoisedColour(image, denoised, 0);
    ASSERT_EQ(result.channelNames()[4], "noisy.R");
    ASSERT_EQ(result.channelNames()[6], "noisy.B");
    EXPECT_TRUE(hasNoisyColour(result));
    EXPECT_FALSE(hasNoisyColour(image));
    EXPECT_EQ(result.at(3, 2, 0), 0.5f);
    EXPECT_EQ(result.at(3, 2, *result.findChannel("noisy.G")), image.at(3, 2, 1));
    EXPECT_EQ(result.at(3, 2, *result.findChannel("Z")), image.at(3, 2, *image.findChannel("Z")));
}

TEST(DenoiseChannels, ADenoisedFrameDenoisesToTheSameColourAgain) {
    const Image image = frameWithDenoiseChannels();
    const Image once = withDenoisedColour(image, denoiseFrame(denoiseInputOf(image, 0)), 0);
    const Image twice = withDenoisedColour(once, denoiseFrame(denoiseInputOf(once, 0)), 0);
    EXPECT_EQ(once, twice);
}

}  // namespace
}  // namespace versor
