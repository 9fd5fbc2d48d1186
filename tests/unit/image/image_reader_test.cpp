#include "renderer/image/image_reader.h"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include "renderer/core/error.h"
#include "renderer/image/exr_writer.h"
#include "renderer/image/png_writer.h"
#include "tests/unit/image/temp_dir.h"

namespace versor {
namespace {

using test::TempDir;

// Writes a uniform image through OpenImageIO directly, for formats and metadata Versor's
// writers do not produce (16-bit PNG, JPEG, a PNG gAMA chunk).
template <typename Code>
void writeWithOiio(const std::string& path, int channels, Code value, const std::string& colorSpace = "",
                   float gamma = 0.0f) {
    OIIO::ImageSpec spec(4, 4, channels, OIIO::TypeDescFromC<Code>::value());
    if (!colorSpace.empty()) spec.attribute("oiio:ColorSpace", colorSpace);
    if (gamma > 0.0f) spec.attribute("oiio:Gamma", gamma);
    spec.attribute("oiio:UnassociatedAlpha", 1);
    std::vector<Code> pixels(std::size_t(4 * 4 * channels), value);
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out);
    ASSERT_TRUE(out->open(path, spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDescFromC<Code>::value(), pixels.data()));
    ASSERT_TRUE(out->close());
}

void truncateTo(const std::string& path, double fraction) {
    const auto size = std::filesystem::file_size(path);
    std::filesystem::resize_file(path, static_cast<std::uintmax_t>(double(size) * fraction));
}

// Runs readImage and returns its IoError message, failing the test if it does not throw one.
std::string readError(const std::string& path) {
    try {
        readImage(path);
    } catch (const IoError& e) {
        return e.what();
    }
    ADD_FAILURE() << "expected an IoError for " << path;
    return {};
}

bool startsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

TEST(ImageReader, MissingFileIsAnIoErrorNamingThePath) {
    const TempDir dir;
    const std::string path = dir.file("missing.png");
    EXPECT_EQ(readError(path), path + ": No such file or directory");
    EXPECT_EQ(readError(dir.path().string()), dir.path().string() + ": not a regular file (a directory)");
}

// OpenImageIO reads /dev/urandom, or waits on a FIFO, forever: both are refused before it opens them.
TEST(ImageReader, NonRegularFileIsRefusedBeforeOpenImageIoSeesIt) {
    const TempDir dir;
    const std::string fifo = dir.file("texture.png");
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    EXPECT_EQ(readError(fifo), fifo + ": not a regular file (a FIFO)");
    EXPECT_EQ(readError("/dev/urandom"), "/dev/urandom: not a regular file (a character device)");
}

TEST(ImageReader, TruncatedPngIsAnIoErrorWithOiiosReason) {
    const TempDir dir;
    const std::string path = dir.file("cut.png");
    std::vector<std::uint8_t> noise(64 * 64 * 3);
    for (std::size_t i = 0; i < noise.size(); ++i) noise[i] = std::uint8_t((i * 2654435761u) >> 24);
    writePng(path, 64, 64, 3, noise);
    truncateTo(path, 0.5);
    const std::string message = readError(path);
    EXPECT_TRUE(startsWith(message, path + ": ")) << message;
    EXPECT_NE(message.find("end of file"), std::string::npos) << message;
}

TEST(ImageReader, TruncatedExrIsAnIoErrorWithOiiosReason) {
    const TempDir dir;
    Image image(64, 64, {"R", "G", "B"});
    for (std::size_t i = 0; i < image.data().size(); ++i) image.data()[i] = float(i % 97) / 97.0f;
    ExrWriteOptions options;
    options.compression = ExrCompression::None;
    for (const double fraction : {0.7, 0.01}) {  // pixel data cut, then the header itself
        const std::string path = dir.file("cut.exr");
        writeExr(path, image, options);
        truncateTo(path, fraction);
        const std::string message = readError(path);
        EXPECT_TRUE(startsWith(message, path + ": ")) << message;
        EXPECT_NE(message.find("Unexpected end of file"), std::string::npos) << message;
    }
}

TEST(ImageReader, FileThatIsNoImageIsAnIoError) {
    const TempDir dir;
    const std::string path = dir.file("notes.png");
    std::ofstream(path) << "this is not a PNG";
    const std::string message = readError(path);
    EXPECT_TRUE(startsWith(message, path + ": ")) << message;
}

TEST(ImageReader, DecodesSrgbPngToLinearAndLeavesAlphaAlone) {
    const TempDir dir;
    const std::string path = dir.file("srgb.png");
    const std::vector<std::uint8_t> pixels = {188, 0, 255, 188};  // R G B A of one pixel
    writePng(path, 1, 1, 4, pixels);
    const Image image = readImage(path);
    ASSERT_EQ(image.channelNames(), (std::vector<std::string>{"R", "G", "B", "A"}));
    // ((188/255 + 0.055) / 1.055)^2.4 = 0.50289; the linear value that displays as 188.
    EXPECT_NEAR(image.at(0, 0, 0), 0.502886, 1e-6);
    EXPECT_EQ(image.at(0, 0, 1), 0.0f);
    EXPECT_EQ(image.at(0, 0, 2), 1.0f);
    EXPECT_EQ(image.at(0, 0, 3), float(188.0 / 255.0));  // alpha is coverage, never decoded
}

TEST(ImageReader, LinearEncodingKeepsTheCodesAsFractions) {
    const TempDir dir;
    const std::string path = dir.file("normal_map.png");
    writePng(path, 1, 1, 3, std::vector<std::uint8_t>{188, 128, 255});
    const Image image = readImage(path, {ColorEncoding::Linear});
    EXPECT_EQ(image.at(0, 0, 0), float(188.0 / 255.0));
    EXPECT_EQ(image.at(0, 0, 1), float(128.0 / 255.0));
    EXPECT_EQ(image.at(0, 0, 2), 1.0f);
}

TEST(ImageReader, SixteenBitPngIsDecodedFromItsFullPrecision) {
    const TempDir dir;
    const std::string path = dir.file("deep.png");
    writeWithOiio<std::uint16_t>(path, 3, 48316);
    const double encoded = 48316.0 / 65535.0;
    const double expected = std::pow((encoded + 0.055) / 1.055, 2.4);
    EXPECT_EQ(readImage(path).at(3, 3, 2), float(expected));
}

TEST(ImageReader, PngGammaChunkIsHonoured) {
    const TempDir dir;
    const std::string path = dir.file("gamma.png");
    writeWithOiio<std::uint8_t>(path, 3, 188, "Gamma2.2", 2.2f);
    EXPECT_NEAR(readImage(path).at(0, 0, 0), std::pow(188.0 / 255.0, 2.2), 1e-6);
}

TEST(ImageReader, JpegIsDecodedAsSrgb) {
    const TempDir dir;
    const std::string path = dir.file("photo.jpg");
    writeWithOiio<std::uint8_t>(path, 3, 188);
    // JPEG is lossy; a flat 8x8 block survives it exactly or within one code (0.0045 here).
    EXPECT_NEAR(readImage(path).at(1, 2, 1), 0.502886, 0.0045);
}

TEST(ImageReader, UntaggedIntegerTiffIsTakenAsSrgb) {
    const TempDir dir;
    const std::string path = dir.file("scan.tif");
    writeWithOiio<std::uint8_t>(path, 3, 188);
    EXPECT_NEAR(readImage(path).at(0, 0, 0), 0.502886, 1e-6);
}

TEST(ImageReader, FloatFilesAreReturnedAsStored) {
    const TempDir dir;
    Image image(2, 1, {"R", "G", "B"});
    image.at(0, 0, 0) = 0.5f;
    image.at(1, 0, 2) = 123.25f;
    writeExr(dir.file("lin.exr"), image);
    const Image exr = readImage(dir.file("lin.exr"), {ColorEncoding::Srgb});  // Srgb applies to integer files only
    EXPECT_EQ(exr, image);
    writeWithOiio<float>(dir.file("sky.hdr"), 3, 3.0f);
    EXPECT_EQ(readImage(dir.file("sky.hdr")).at(0, 0, 0), 3.0f);  // RGBE stores 3 exactly
}

}  // namespace
}  // namespace versor
