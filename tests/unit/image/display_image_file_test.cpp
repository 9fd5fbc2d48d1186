#include "renderer/image/display_image_file.h"

#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "renderer/core/error.h"
#include "tests/unit/image/temp_dir.h"

namespace versor {
namespace {

using test::TempDir;

// 2 x 1 pixels: mid-grey opaque, then white at half coverage (premultiplied).
Image greyAndHalfWhite() {
    Image image(2, 1, {"R", "G", "B", "A"});
    for (int c = 0; c < 3; ++c) {
        image.at(0, 0, c) = 0.18f;
        image.at(1, 0, c) = 0.5f;
    }
    image.at(0, 0, 3) = 1.0f;
    image.at(1, 0, 3) = 0.5f;
    return image;
}

struct ReadBack {
    int channels = 0;
    OIIO::TypeDesc format;
    std::vector<float> values;  // as stored, scaled to [0, 1]
};

ReadBack readBack(const std::string& path) {
    // Straight alpha as stored: OpenImageIO would otherwise premultiply the colour by it.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path, &config);
    EXPECT_TRUE(in) << OIIO::geterror();
    if (!in) return {};
    ReadBack result;
    result.channels = in->spec().nchannels;
    result.format = in->spec().format;
    result.values.resize(std::size_t(in->spec().width) * std::size_t(in->spec().height) * std::size_t(result.channels));
    EXPECT_TRUE(in->read_image(0, 0, 0, result.channels, OIIO::TypeDesc::FLOAT, result.values.data()));
    return result;
}

TEST(DisplayImageFile, FormatFollowsTheExtension) {
    EXPECT_EQ(displayFileFormatOf("a.png"), DisplayFileFormat::Png);
    EXPECT_EQ(displayFileFormatOf("r/a.####.JPG"), DisplayFileFormat::Jpeg);
    EXPECT_EQ(displayFileFormatOf("a.jpeg"), DisplayFileFormat::Jpeg);
    EXPECT_EQ(displayFileFormatOf("a.tif"), DisplayFileFormat::Tiff);
    EXPECT_EQ(displayFileFormatOf("a.TIFF"), DisplayFileFormat::Tiff);
    EXPECT_EQ(displayFileFormatOf("a.exr"), std::nullopt);
    EXPECT_EQ(displayFileFormatOf("png"), std::nullopt);
    EXPECT_EQ(displayFileFormatOf("dir.png/a"), std::nullopt);
}

TEST(DisplayImageFile, PngIsEightBitRgbaWithStraightAlpha) {
    const TempDir dir;
    writeDisplayImage(dir.file("out/a.png"), DisplayFileFormat::Png, greyAndHalfWhite(), {DisplayView::Standard, 0});
    const ReadBack png = readBack(dir.file("out/a.png"));
    ASSERT_EQ(png.channels, 4);
    EXPECT_EQ(png.format, OIIO::TypeDesc::UINT8);
    const auto code = [&](std::size_t i) { return std::lround(png.values[i] * 255.0f); };
    EXPECT_EQ(code(0), 118);  // sRGB of 0.18
    EXPECT_EQ(code(3), 255);
    EXPECT_EQ(code(4), 255);  // 0.5 / 0.5: white, not grey
    EXPECT_EQ(code(7), 128);
}

TEST(DisplayImageFile, JpegIsEightBitRgbWithoutAlpha) {
    const TempDir dir;
    writeDisplayImage(dir.file("a.jpg"), DisplayFileFormat::Jpeg, greyAndHalfWhite(), {DisplayView::Standard, 0});
    const ReadBack jpeg = readBack(dir.file("a.jpg"));
    ASSERT_EQ(jpeg.channels, 3);
    EXPECT_EQ(jpeg.format, OIIO::TypeDesc::UINT8);
    // Lossy, and the two pixels share chroma blocks: near the alpha-dropped codes 118 and 188.
    EXPECT_NEAR(jpeg.values[0] * 255.0f, 118.0f, 4.0f);
    EXPECT_NEAR(jpeg.values[3] * 255.0f, 188.0f, 4.0f);
}

TEST(DisplayImageFile, TiffIsSixteenBitRgba) {
    const TempDir dir;
    writeDisplayImage(dir.file("a.tif"), DisplayFileFormat::Tiff, greyAndHalfWhite(), {DisplayView::Standard, 0});
    const ReadBack tiff = readBack(dir.file("a.tif"));
    ASSERT_EQ(tiff.channels, 4);
    EXPECT_EQ(tiff.format, OIIO::TypeDesc::UINT16);
    // 1.055 * 0.18^(1/2.4) - 0.055 = 0.461356 -> 30235.4 of 65535
    EXPECT_NEAR(tiff.values[0] * 65535.0f, 30235.0f, 2.0f);
    EXPECT_EQ(std::lround(tiff.values[7] * 65535.0f), 32768);
}

TEST(DisplayImageFile, TheViewAndExposureChangeThePicture) {
    const TempDir dir;
    Image image(1, 1, {"R", "G", "B"});
    for (int c = 0; c < 3; ++c) image.at(0, 0, c) = 2.0f;
    writeDisplayImage(dir.file("s.png"), DisplayFileFormat::Png, image, {DisplayView::Standard, 0});
    writeDisplayImage(dir.file("f.png"), DisplayFileFormat::Png, image, {DisplayView::Filmic, 0});
    writeDisplayImage(dir.file("d.png"), DisplayFileFormat::Png, image, {DisplayView::Standard, -4});
    EXPECT_EQ(std::lround(readBack(dir.file("s.png")).values[0] * 255.0f), 255);
    EXPECT_LT(std::lround(readBack(dir.file("f.png")).values[0] * 255.0f), 255);
    // 2 / 2^4 = 0.125 -> 1.055 * 0.125^(1/2.4) - 0.055 = 0.388572 -> 99.09 -> 99
    EXPECT_EQ(std::lround(readBack(dir.file("d.png")).values[0] * 255.0f), 99);
}

TEST(DisplayImageFile, FailuresAreIoErrorsNamingThePathAndLeaveNoFile) {
    const TempDir dir;
    std::ofstream(dir.file("file")) << "x";
    for (const char* name : {"file/a.png", "file/a.jpg", "file/a.tif"}) {
        const std::string target = dir.file(name);
        try {
            writeDisplayImage(target, *displayFileFormatOf(target), greyAndHalfWhite(), {});
            FAIL() << "expected an IoError for " << name;
        } catch (const IoError& e) {
            EXPECT_EQ(std::string(e.what()).rfind(target + ": ", 0), 0u) << e.what();
        }
    }
    EXPECT_THROW(writeDisplayImage(dir.file("e.png"), DisplayFileFormat::Png, Image(), {}), IoError);
    EXPECT_THROW(writeDisplayImage(dir.file("g.png"), DisplayFileFormat::Png, Image(1, 1, {"R", "G"}), {}), IoError);
    EXPECT_EQ(TempDir::list(dir.path()), std::set<std::string>{"file"});
}

}  // namespace
}  // namespace versor
