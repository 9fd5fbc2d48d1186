#include "renderer/image/png_encoder.h"

#include <cstring>
#include <string>

#include <gtest/gtest.h>
#include <png.h>

#include "renderer/core/error.h"

namespace versor {
namespace {

// libpng's own reader, asked for the encoded channel layout.
std::vector<std::uint8_t> decode(const std::vector<unsigned char>& png, int channels, int& width, int& height) {
    static constexpr png_uint_32 kFormats[] = {PNG_FORMAT_GRAY, PNG_FORMAT_GA, PNG_FORMAT_RGB, PNG_FORMAT_RGBA};
    png_image image;
    std::memset(&image, 0, sizeof image);
    image.version = PNG_IMAGE_VERSION;
    EXPECT_NE(png_image_begin_read_from_memory(&image, png.data(), png.size()), 0) << image.message;
    width = int(image.width);
    height = int(image.height);
    image.format = kFormats[channels - 1];
    std::vector<std::uint8_t> pixels(PNG_IMAGE_SIZE(image));
    EXPECT_NE(png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr), 0) << image.message;
    png_image_free(&image);
    return pixels;
}

// A smooth ramp with some structure: compressible, so the two settings differ in size.
std::vector<std::uint8_t> ramp(int width, int height, int channels) {
    std::vector<std::uint8_t> pixels;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < channels; ++c)
                pixels.push_back(std::uint8_t((x * 3 + y * 5 + c * 40 + x * y / 7) & 255));
    return pixels;
}

TEST(PngEncoder, EveryChannelCountDecodesToTheSameBytesAtBothSettings) {
    for (int channels = 1; channels <= 4; ++channels)
        for (const PngCompression compression : {PngCompression::Fast, PngCompression::Small}) {
            const std::vector<std::uint8_t> pixels = ramp(5, 3, channels);
            const std::vector<unsigned char> png = encodePng(5, 3, channels, pixels, compression);
            ASSERT_GT(png.size(), 8u);
            EXPECT_EQ(std::string(png.begin() + 1, png.begin() + 4), "PNG");
            EXPECT_NE(std::string(png.begin(), png.end()).find("sRGB"), std::string::npos) << "no sRGB chunk";
            int width = 0, height = 0;
            EXPECT_EQ(decode(png, channels, width, height), pixels) << channels << " channels";
            EXPECT_EQ(width, 5);
            EXPECT_EQ(height, 3);
        }
}

TEST(PngEncoder, SmallCompressesHarderThanFast) {
    const std::vector<std::uint8_t> pixels = ramp(128, 128, 3);
    EXPECT_LT(encodePng(128, 128, 3, pixels, PngCompression::Small).size(),
              encodePng(128, 128, 3, pixels, PngCompression::Fast).size());
}

TEST(PngEncoder, RejectsSizesThatDoNotMatchThePixels) {
    const auto message = [](int width, int height, int channels, std::size_t bytes) {
        try {
            encodePng(width, height, channels, std::vector<std::uint8_t>(bytes), PngCompression::Fast);
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("encoded without an error");
    };
    EXPECT_EQ(message(2, 2, 3, 11), "11 bytes given for 2 x 2 pixels of 3 channels");
    EXPECT_EQ(message(1, 1, 5, 5), "a PNG needs a positive size and 1 to 4 channels, got 1 x 1 x 5");
    EXPECT_EQ(message(0, 1, 3, 0), "a PNG needs a positive size and 1 to 4 channels, got 0 x 1 x 3");
}

}  // namespace
}  // namespace versor
