#include "renderer/image/exr_file_check.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include "renderer/image/exr_writer.h"
#include "tests/unit/image/temp_dir.h"

namespace versor {
namespace {

using test::TempDir;

constexpr const char* kKey = "versor:renderKey";

// A 64 x 40 frame as the renderer writes it, with a render key.
std::string writeFrame(const TempDir& dir, const std::string& name, ExrCompression compression) {
    Image image(64, 40, {"R", "G", "B", "A"});
    for (std::size_t i = 0; i < image.data().size(); ++i) image.data()[i] = float(i % 97) / 7.0f;
    ExrWriteOptions options;
    options.compression = compression;
    options.attributes = {{kKey, std::string("0123456789abcdef")}, {"frame", 7}};
    writeExr(dir.file(name), image, options);
    return dir.file(name);
}

TEST(ExrFileCheck, CompleteFrameReadsWithItsStringAttribute) {
    const TempDir dir;
    const ExrFileCheck check = checkExrFile(writeFrame(dir, "f.exr", ExrCompression::Zip), kKey);
    EXPECT_TRUE(check.isExr && check.headersRead && check.pixelsRead) << check.problem;
    EXPECT_TRUE(check.hasAttribute);
    EXPECT_EQ(check.attributeType, "string");
    EXPECT_EQ(check.attributeValue, "0123456789abcdef");
    EXPECT_FALSE(check.deep);
    EXPECT_EQ(check.problem, "");
}

TEST(ExrFileCheck, OtherAttributeTypesAndMissingAttributesAreReported) {
    const TempDir dir;
    const std::string path = writeFrame(dir, "f.exr", ExrCompression::None);
    const ExrFileCheck frame = checkExrFile(path, "frame");
    EXPECT_TRUE(frame.hasAttribute);
    EXPECT_EQ(frame.attributeType, "int");
    EXPECT_EQ(frame.attributeValue, "");
    const ExrFileCheck missing = checkExrFile(path, "no:such");
    EXPECT_FALSE(missing.hasAttribute);
    EXPECT_TRUE(missing.pixelsRead);
}

TEST(ExrFileCheck, FileCutShortFailsInItsPixelsOrHeaders) {
    const TempDir dir;
    for (ExrCompression compression : {ExrCompression::None, ExrCompression::Zip, ExrCompression::Piz}) {
        const std::string path = writeFrame(dir, "f.exr", compression);
        const auto size = std::filesystem::file_size(path);
        for (double fraction : {0.95, 0.6, 0.2}) {
            const std::string cut = dir.file("cut.exr");
            std::filesystem::copy_file(path, cut, std::filesystem::copy_options::overwrite_existing);
            std::filesystem::resize_file(cut, std::uintmax_t(double(size) * fraction));
            const ExrFileCheck check = checkExrFile(cut, kKey);
            EXPECT_TRUE(check.isExr);
            EXPECT_FALSE(check.pixelsRead) << int(compression) << " at " << fraction;
            EXPECT_NE(check.problem, "") << int(compression) << " at " << fraction;
        }
    }
}

TEST(ExrFileCheck, CorruptedCompressedDataFails) {
    const TempDir dir;
    const std::string path = writeFrame(dir, "f.exr", ExrCompression::Zip);
    const auto size = std::filesystem::file_size(path);
    {
        std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(std::streamoff(size - 200));
        const std::vector<char> garbage(150, '\x5a');
        f.write(garbage.data(), std::streamsize(garbage.size()));
    }
    const ExrFileCheck check = checkExrFile(path, kKey);
    EXPECT_TRUE(check.headersRead);
    EXPECT_FALSE(check.pixelsRead);
    EXPECT_NE(check.problem, "");
}

TEST(ExrFileCheck, NonExrAndMissingFilesAreNamedAsSuch) {
    const TempDir dir;
    std::ofstream(dir.file("text.exr")) << "not an image at all";
    const ExrFileCheck text = checkExrFile(dir.file("text.exr"), kKey);
    EXPECT_FALSE(text.isExr);
    EXPECT_EQ(text.problem, "not an OpenEXR file");
    const ExrFileCheck missing = checkExrFile(dir.file("missing.exr"), kKey);
    EXPECT_FALSE(missing.isExr);
    EXPECT_EQ(missing.problem, "No such file or directory");
}

TEST(ExrFileCheck, FifoIsNotOpened) {
    const TempDir dir;
    ASSERT_EQ(::mkfifo(dir.file("frame.exr").c_str(), 0600), 0);
    const ExrFileCheck fifo = checkExrFile(dir.file("frame.exr"), kKey);
    EXPECT_FALSE(fifo.isExr);
    EXPECT_EQ(fifo.problem, "not a regular file (a FIFO)");
}

TEST(ExrFileCheck, EveryLevelOfATiledMipmappedFileIsRead) {
    const TempDir dir;
    // Tiled with MIP levels, written by OpenImageIO (Versor writes scan lines only).
    const std::string tiled = dir.file("tiled.exr");
    {
        std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(tiled);
        ASSERT_TRUE(out);
        OIIO::ImageSpec spec(64, 40, 3, OIIO::TypeDesc::HALF);
        spec.tile_width = spec.tile_height = 16;
        spec.attribute(kKey, "k");
        spec.attribute("compression", "zip");
        spec.attribute("textureformat", "Plain Texture");  // OpenImageIO's switch to MIPMAP_LEVELS
        ASSERT_TRUE(out->open(tiled, spec)) << out->geterror();
        const std::vector<float> pixels(64 * 40 * 3, 0.5f);
        for (;;) {
            ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, pixels.data())) << out->geterror();
            if (spec.width == 1 && spec.height == 1) break;
            spec.width = std::max(1, spec.width / 2);
            spec.height = std::max(1, spec.height / 2);
            spec.full_width = spec.width;
            spec.full_height = spec.height;
            ASSERT_TRUE(out->open(tiled, spec, OIIO::ImageOutput::AppendMIPLevel)) << out->geterror();
        }
        ASSERT_TRUE(out->close());
    }
    const ExrFileCheck whole = checkExrFile(tiled, kKey);
    EXPECT_TRUE(whole.pixelsRead) << whole.problem;
    EXPECT_EQ(whole.attributeValue, "k");
    // The smallest levels are at the end: cutting a little off breaks only them.
    std::filesystem::resize_file(tiled, std::filesystem::file_size(tiled) - 20);
    const ExrFileCheck cut = checkExrFile(tiled, kKey);
    EXPECT_TRUE(cut.headersRead);
    EXPECT_FALSE(cut.pixelsRead);
}

TEST(ExrFileCheck, EveryPartOfAMultiPartFileIsRead) {
    const TempDir dir;
    const std::string path = dir.file("parts.exr");
    {
        std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(path);
        ASSERT_TRUE(out);
        OIIO::ImageSpec specs[2] = {OIIO::ImageSpec(32, 16, 3, OIIO::TypeDesc::FLOAT),
                                    OIIO::ImageSpec(32, 16, 1, OIIO::TypeDesc::FLOAT)};
        specs[0].attribute(kKey, "k");
        specs[0].attribute("compression", "none");
        specs[1].attribute("compression", "none");
        ASSERT_TRUE(out->open(path, 2, specs)) << out->geterror();
        const std::vector<float> pixels(32 * 16 * 3, 0.25f);
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()));
        ASSERT_TRUE(out->open(path, specs[1], OIIO::ImageOutput::AppendSubimage));
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()));
        ASSERT_TRUE(out->close());
    }
    EXPECT_TRUE(checkExrFile(path, kKey).pixelsRead);
    // Cutting into the second part's pixels (the last bytes of the file) is found.
    std::filesystem::resize_file(path, std::filesystem::file_size(path) - 100);
    EXPECT_FALSE(checkExrFile(path, kKey).pixelsRead);
}

}  // namespace
}  // namespace versor
