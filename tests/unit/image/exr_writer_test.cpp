#include "renderer/image/exr_writer.h"

#include <signal.h>
#include <sys/resource.h>

#include <bit>
#include <cmath>
#include <fstream>
#include <iterator>
#include <random>

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfDoubleAttribute.h>
#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfMatrixAttribute.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <gtest/gtest.h>

#include "renderer/core/error.h"
#include "renderer/image/image_reader.h"
#include "tests/unit/image/temp_dir.h"

namespace versor {
namespace {

using test::TempDir;

// Seeded values spanning many magnitudes and both signs, plus edge cases.
Image testImage(int width, int height, std::vector<std::string> channels) {
    Image image(width, height, std::move(channels));
    std::mt19937 rng(1234);
    std::uniform_real_distribution<float> mantissa(-1.0f, 1.0f);
    std::uniform_int_distribution<int> exponent(-12, 12);
    for (float& v : image.data()) v = std::ldexp(mantissa(rng), exponent(rng));
    image.data()[0] = 0.0f;
    image.data()[1] = 1.0f;
    image.data()[2] = 1e-30f;  // a float subnormal-range value, below half's range
    return image;
}

std::string readAll(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Reads `path` back through OpenImageIO (readImage) in the image's channel order.
std::vector<float> readBack(const std::string& path, const Image& like) {
    const Image read = readImage(path);
    EXPECT_EQ(read.width(), like.width());
    EXPECT_EQ(read.height(), like.height());
    std::vector<float> values;
    for (int y = 0; y < like.height(); ++y)
        for (int x = 0; x < like.width(); ++x)
            for (const std::string& name : like.channelNames())
                values.push_back(read.at(x, y, read.channelIndex(name)));
    return values;
}

class ExrCompressionTest : public ::testing::TestWithParam<ExrCompression> {};

TEST_P(ExrCompressionTest, FloatRoundTripIsBitExact) {
    const TempDir dir;
    const Image image = testImage(37, 19, {"R", "G", "B", "Z", "albedo.R"});
    ExrWriteOptions options;
    options.compression = GetParam();
    writeExr(dir.file("f.exr"), image, options);
    const std::vector<float> read = readBack(dir.file("f.exr"), image);
    ASSERT_EQ(read.size(), image.data().size());
    for (std::size_t i = 0; i < read.size(); ++i)
        ASSERT_EQ(std::bit_cast<std::uint32_t>(read[i]), std::bit_cast<std::uint32_t>(image.data()[i])) << i;
}

TEST_P(ExrCompressionTest, HalfRoundTripRoundsToTheNearestHalf) {
    const TempDir dir;
    const Image image = testImage(37, 19, {"R", "G", "B"});
    ExrWriteOptions options;
    options.compression = GetParam();
    options.pixelType = ExrPixelType::Half;
    writeExr(dir.file("h.exr"), image, options);
    const std::vector<float> read = readBack(dir.file("h.exr"), image);
    for (std::size_t i = 0; i < read.size(); ++i) {
        const float v = image.data()[i];
        ASSERT_EQ(read[i], float(Imath::half(v))) << i;
        // Half keeps 11 significant bits: relative error at most 2^-11 in the normal range,
        // absolute error at most half the smallest subnormal step (2^-25) below it.
        ASSERT_LE(std::abs(read[i] - v), std::max(std::abs(v) * 0x1p-11f, 0x1p-25f)) << i;
    }
}

INSTANTIATE_TEST_SUITE_P(ExrWriter, ExrCompressionTest,
                         ::testing::Values(ExrCompression::None, ExrCompression::Zip, ExrCompression::Piz),
                         [](const auto& info) {
                             switch (info.param) {
                                 case ExrCompression::None: return std::string("None");
                                 case ExrCompression::Zip: return std::string("Zip");
                                 case ExrCompression::Piz: return std::string("Piz");
                                 case ExrCompression::Dwaa: return std::string("Dwaa");
                             }
                             return std::string("Unknown");
                         });

// DWAA is lossless for channels other than R, G, B, Y (in any layer), so every compression
// must give back exactly the half values of a depth or variance channel.
TEST(ExrWriter, NonColourChannelsAreExactInHalfWithEveryCompression) {
    const TempDir dir;
    const Image image = testImage(16, 16, {"Z", "variance.R", "mask"});
    for (const ExrCompression compression :
         {ExrCompression::None, ExrCompression::Zip, ExrCompression::Piz, ExrCompression::Dwaa}) {
        ExrWriteOptions options;
        options.compression = compression;
        options.pixelType = ExrPixelType::Half;
        writeExr(dir.file("z.exr"), image, options);
        const std::vector<float> read = readBack(dir.file("z.exr"), image);
        for (std::size_t i = 0; i < read.size(); ++i)
            ASSERT_EQ(read[i], float(Imath::half(image.data()[i]))) << "compression " << int(compression) << ", " << i;
    }
}

TEST(ExrWriter, DwaaIsCloseOnColourAndExactElsewhere) {
    const TempDir dir;
    // A smooth image, the kind DWAA is meant for.
    Image image(32, 32, {"R", "G", "B", "Z"});
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
            image.at(x, y, 0) = 0.25f + 0.5f * float(x) / 31.0f;
            image.at(x, y, 1) = 0.5f;
            image.at(x, y, 2) = 0.25f + 0.5f * float(y) / 31.0f;
            image.at(x, y, 3) = 1.0f + float(x * 32 + y);
        }
    ExrWriteOptions options;
    options.compression = ExrCompression::Dwaa;
    writeExr(dir.file("d.exr"), image, options);
    const Image read = readImage(dir.file("d.exr"));
    double maxColourError = 0;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
            for (int c = 0; c < 3; ++c)
                maxColourError = std::max<double>(
                    maxColourError,
                    std::abs(read.at(x, y, read.channelIndex(std::string(1, "RGB"[c]))) - image.at(x, y, c)));
            ASSERT_EQ(read.at(x, y, read.channelIndex("Z")), image.at(x, y, 3));
        }
    // At the default level 45 DWAA is meant to be visually lossless: within one 8-bit display
    // step of these mid-grey values (OpenEXR 3.1 gives a largest error of 0.0030 here).
    EXPECT_LT(maxColourError, 1.0 / 255.0);
    Imf::InputFile in(dir.file("d.exr").c_str());
    EXPECT_EQ(in.header().compression(), Imf::DWAA_COMPRESSION);
}

TEST(ExrWriter, HalfSaturatesBeyondItsRangeInsteadOfBecomingInfinite) {
    const TempDir dir;
    Image image(3, 1, {"R"});
    image.at(0, 0, 0) = 1e6f;
    image.at(1, 0, 0) = -1e9f;
    image.at(2, 0, 0) = std::numeric_limits<float>::infinity();
    ExrWriteOptions options;
    options.pixelType = ExrPixelType::Half;
    writeExr(dir.file("s.exr"), image, options);
    const Image read = readImage(dir.file("s.exr"));
    EXPECT_EQ(read.at(0, 0, 0), 65504.0f);
    EXPECT_EQ(read.at(1, 0, 0), -65504.0f);
    EXPECT_EQ(read.at(2, 0, 0), std::numeric_limits<float>::infinity());
}

TEST(ExrWriter, PerChannelPixelTypeOverridesTheDefault) {
    const TempDir dir;
    Image image(2, 2, {"R", "G", "B", "Z"});
    image.at(1, 1, 3) = 1234.567f;  // not representable in half
    ExrWriteOptions options;
    options.pixelType = ExrPixelType::Half;
    options.channelPixelTypes["Z"] = ExrPixelType::Float;
    writeExr(dir.file("p.exr"), image, options);
    Imf::InputFile in(dir.file("p.exr").c_str());
    EXPECT_EQ(in.header().channels().findChannel("R")->type, Imf::HALF);
    EXPECT_EQ(in.header().channels().findChannel("Z")->type, Imf::FLOAT);
    EXPECT_EQ(readImage(dir.file("p.exr")).at(1, 1, 3), 1234.567f);
    options.channelPixelTypes["nope"] = ExrPixelType::Float;
    EXPECT_THROW(writeExr(dir.file("q.exr"), image, options), IoError);
}

TEST(ExrWriter, HeaderAttributesAreReadableWithOpenExr) {
    const TempDir dir;
    Mat4 worldToCamera = Mat4::identity();
    worldToCamera.m[0][3] = 5.0;  // translation by +5 in x, column-vector convention
    worldToCamera.m[1][0] = 0.25;
    ExrWriteOptions options;
    options.attributes = {{"versor:seed", std::string("18446744073709551615")},
                          {"samplesPerPixel", 64},
                          {"frame", 42},
                          {"renderTimeSeconds", 12.5f},
                          {"time", 1.0 / 3.0},
                          {"worldToCamera", worldToCamera}};
    writeExr(dir.file("a.exr"), Image(2, 2, {"R", "G", "B"}), options);

    Imf::InputFile in(dir.file("a.exr").c_str());
    const Imf::Header& h = in.header();
    EXPECT_EQ(h.typedAttribute<Imf::StringAttribute>("versor:seed").value(), "18446744073709551615");
    EXPECT_EQ(h.typedAttribute<Imf::IntAttribute>("samplesPerPixel").value(), 64);
    EXPECT_EQ(h.typedAttribute<Imf::IntAttribute>("frame").value(), 42);
    EXPECT_EQ(h.typedAttribute<Imf::FloatAttribute>("renderTimeSeconds").value(), 12.5f);
    EXPECT_EQ(h.typedAttribute<Imf::DoubleAttribute>("time").value(), 1.0 / 3.0);
    const Imath::M44f m = h.typedAttribute<Imf::M44fAttribute>("worldToCamera").value();
    // Imath is row-vector: the point (1, 2, 3) maps to p * m, which must be M * p.
    const Imath::V3f p = Imath::V3f(1, 2, 3) * m;
    EXPECT_EQ(p, Imath::V3f(6.0f, 2.25f, 3.0f));
    EXPECT_EQ(h.compression(), Imf::ZIP_COMPRESSION);
}

TEST(ExrWriter, RefusesAttributesTheWriterOwns) {
    const TempDir dir;
    ExrWriteOptions options;
    options.attributes = {{"compression", std::string("none")}};
    EXPECT_THROW(writeExr(dir.file("r.exr"), Image(1, 1, {"R"}), options), IoError);
    EXPECT_TRUE(TempDir::list(dir.path()).empty());
}

TEST(ExrWriter, LayeredChannelNamesFormLayers) {
    const TempDir dir;
    const Image image(2, 2, {"R", "G", "B", "albedo.R", "albedo.G", "albedo.B", "normal.X", "normal.Y", "normal.Z"});
    writeExr(dir.file("l.exr"), image);
    Imf::InputFile in(dir.file("l.exr").c_str());
    std::set<std::string> layers;
    in.header().channels().layers(layers);
    EXPECT_EQ(layers, (std::set<std::string>{"albedo", "normal"}));
    Imf::ChannelList::ConstIterator first, last;
    in.header().channels().channelsInLayer("albedo", first, last);
    std::set<std::string> albedo;
    for (auto it = first; it != last; ++it) albedo.insert(it.name());
    EXPECT_EQ(albedo, (std::set<std::string>{"albedo.R", "albedo.G", "albedo.B"}));
    const Image read = readImage(dir.file("l.exr"));
    for (const std::string& name : image.channelNames()) EXPECT_TRUE(read.findChannel(name)) << name;
}

TEST(ExrWriter, CreatesMissingParentDirectories) {
    const TempDir dir;
    writeExr(dir.file("renders/shot1/f_0001.exr"), Image(1, 1, {"R", "G", "B"}));
    EXPECT_TRUE(std::filesystem::is_regular_file(dir.file("renders/shot1/f_0001.exr")));
}

TEST(ExrWriter, UncreatableLocationIsAnIoErrorAndLeavesNoFile) {
    const TempDir dir;
    std::ofstream(dir.file("not_a_dir")) << "x";
    const std::string target = dir.file("not_a_dir/f_0001.exr");
    try {
        writeExr(target, Image(1, 1, {"R", "G", "B"}));
        FAIL() << "expected an IoError";
    } catch (const IoError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(target + ": ", 0), 0u) << e.what();
    }
    EXPECT_EQ(TempDir::list(dir.path()), std::set<std::string>{"not_a_dir"});
}

TEST(ExrWriter, ReplacesAnExistingTargetOnSuccessOnly) {
    const TempDir dir;
    const std::string target = dir.file("f.exr");
    Image first(2, 2, {"R", "G", "B"});
    first.at(0, 0, 0) = 1.0f;
    writeExr(target, first);
    const std::string before = readAll(target);

    ExrWriteOptions refused;
    refused.attributes = {{"dataWindow", 3}};
    EXPECT_THROW(writeExr(target, Image(2, 2, {"R", "G", "B"}), refused), IoError);
    EXPECT_EQ(readAll(target), before);
    EXPECT_EQ(TempDir::list(dir.path()), std::set<std::string>{"f.exr"});

    Image second(2, 2, {"R", "G", "B"});
    second.at(0, 0, 0) = 2.0f;
    writeExr(target, second);
    EXPECT_EQ(readImage(target).at(0, 0, 0), 2.0f);
    EXPECT_EQ(TempDir::list(dir.path()), std::set<std::string>{"f.exr"});
}

TEST(ExrWriter, AnUncommittedFileIsUnderItsNameOnlyOnceCommitted) {
    const TempDir dir;
    const std::string target = dir.file("f.exr");
    Image image(3, 2, {"R", "G", "B"});
    image.at(2, 1, 1) = 0.25f;
    std::unique_ptr<AtomicFile> file = writeExrUncommitted(target, image);
    EXPECT_FALSE(std::filesystem::exists(target));
    EXPECT_TRUE(std::filesystem::is_regular_file(file->temporaryPath()));
    file->commit();
    EXPECT_EQ(readImage(target).at(2, 1, 1), 0.25f);
    EXPECT_EQ(TempDir::list(dir.path()), std::set<std::string>{"f.exr"});
    // Dropped uncommitted: the temporary goes, the file there stays as it was.
    writeExrUncommitted(target, Image(1, 1, {"R", "G", "B"})).reset();
    EXPECT_EQ(readImage(target).width(), 3);
    EXPECT_EQ(TempDir::list(dir.path()), std::set<std::string>{"f.exr"});
}

// The kernel refuses writes past RLIMIT_FSIZE with EFBIG, as a full disk refuses them with
// ENOSPC: a failure in the middle of the pixel data, after the temporary file exists.
TEST(ExrWriter, WriteFailureMidFileLeavesNeitherTargetNorTemporary) {
    const TempDir dir;
    const std::string target = dir.file("big.exr");
    const Image image = testImage(128, 128, {"R", "G", "B"});
    // About 196 kB either way (random floats do not compress), far above the limit; the
    // failure surfaces from a serial write and from one whose compression runs on threads.
    ExrWriteOptions serial;
    serial.compression = ExrCompression::None;
    ExrWriteOptions threaded;
    threaded.compression = ExrCompression::Zip;
    threaded.threads = 2;

    for (const ExrWriteOptions& options : {serial, threaded}) {
        rlimit saved{};
        ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
        const auto previousHandler = ::signal(SIGXFSZ, SIG_IGN);
        rlimit limited = saved;
        limited.rlim_cur = 16384;
        ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &limited), 0);
        std::string message;
        try {
            writeExr(target, image, options);
        } catch (const IoError& e) {
            message = e.what();
        }
        ::setrlimit(RLIMIT_FSIZE, &saved);
        ::signal(SIGXFSZ, previousHandler);

        EXPECT_EQ(message.rfind(target + ": cannot write: File too large", 0), 0u) << message;
        EXPECT_TRUE(TempDir::list(dir.path()).empty());
    }
}

// Zip compresses 16 scan lines per block and PIZ 32, each block on its own: 100 lines are
// several blocks for every compression, so worker threads really split the work.
TEST(ExrWriter, EncodingThreadsWriteTheSameBytesAsOneThread) {
    const TempDir dir;
    const Image image = testImage(40, 100, {"R", "G", "B", "A"});
    for (const ExrCompression compression :
         {ExrCompression::Zip, ExrCompression::Piz, ExrCompression::Dwaa, ExrCompression::None}) {
        ExrWriteOptions options;
        options.compression = compression;
        writeExr(dir.file("serial.exr"), image, options);
        options.threads = 3;
        writeExr(dir.file("threaded.exr"), image, options);
        EXPECT_EQ(readAll(dir.file("threaded.exr")), readAll(dir.file("serial.exr")))
            << "compression " << static_cast<int>(compression);
    }
}

TEST(ExrWriter, AnEncodingThreadCountBelowOneIsAnIoErrorAndWritesNothing) {
    const TempDir dir;
    ExrWriteOptions options;
    options.threads = 0;
    try {
        writeExr(dir.file("t.exr"), testImage(2, 2, {"R"}), options);
        ADD_FAILURE() << "no error";
    } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find("encoding thread count must be at least 1, got 0"), std::string::npos)
            << e.what();
    }
    EXPECT_TRUE(TempDir::list(dir.path()).empty());
}

TEST(ExrWriter, EmptyImageIsAnIoError) {
    const TempDir dir;
    EXPECT_THROW(writeExr(dir.file("e.exr"), Image(0, 4, {"R"})), IoError);
    EXPECT_THROW(writeExr(dir.file("e.exr"), Image(4, 4, {})), IoError);
    EXPECT_TRUE(TempDir::list(dir.path()).empty());
}

}  // namespace
}  // namespace versor
