#include "renderer/image/png_writer.h"

#include <cmath>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>

#include "renderer/core/error.h"
#include "renderer/image/image_reader.h"
#include "renderer/image/srgb.h"
#include "renderer/image/tone_map.h"
#include "tests/unit/image/temp_dir.h"

namespace versor {
namespace {

using test::TempDir;

TEST(ToneMap, AcesFittedMatchesTheHandComputedCurve) {
    const ToneMapOptions aces;
    EXPECT_EQ(toneMap(0.0, aces), 0.0);
    // f(0.18) = 0.18 (2.51 * 0.18 + 0.03) / (0.18 (2.43 * 0.18 + 0.59) + 0.14)
    //         = 0.086724 / 0.324932 = 0.266899
    EXPECT_NEAR(toneMap(0.18, aces), 0.086724 / 0.324932, 1e-12);
    EXPECT_EQ(toneMap(100.0, aces), 1.0);  // the curve passes 1 near x = 10 and is clamped
    EXPECT_EQ(toneMap(std::numeric_limits<double>::infinity(), aces), 1.0);
    EXPECT_EQ(toneMap(-1.0, aces), 0.0);
    EXPECT_EQ(toneMap(std::nan(""), aces), 0.0);
}

TEST(ToneMap, ExposureScalesByPowersOfTwoBeforeTheCurve) {
    const ToneMapOptions clampPlusOne{1.0, ToneCurve::Clamp};
    EXPECT_EQ(toneMap(0.25, clampPlusOne), 0.5);
    EXPECT_EQ(toneMap(0.75, clampPlusOne), 1.0);
    const ToneMapOptions acesMinusTwo{-2.0, ToneCurve::AcesFitted};
    EXPECT_EQ(toneMap(0.72, acesMinusTwo), toneMap(0.18, ToneMapOptions{}));
}

TEST(ToneMap, SrgbCodesRoundToNearest) {
    EXPECT_EQ(linearToSrgb8(0.0), 0);
    EXPECT_EQ(linearToSrgb8(1.0), 255);
    // 1.055 * 0.5^(1/2.4) - 0.055 = 0.735357, * 255 = 187.52 -> 188
    EXPECT_EQ(linearToSrgb8(0.5), 188);
    // The linear segment: 12.92 * 0.001 * 255 = 3.29 -> 3
    EXPECT_EQ(linearToSrgb8(0.001), 3);
}

TEST(PngWriter, PreviewHasTheHandComputedCodes) {
    const TempDir dir;
    Image image(4, 1, {"R", "G", "B"});
    image.at(0, 0, 0) = 0.0f;
    image.at(1, 0, 0) = 0.18f;
    image.at(2, 0, 0) = 1000.0f;
    image.at(3, 0, 0) = std::numeric_limits<float>::quiet_NaN();
    image.at(1, 0, 1) = 0.5f;
    writePreviewPng(dir.file("preview/p.png"), image);
    const Image read = readImage(dir.file("preview/p.png"), {ColorEncoding::Linear});
    const auto code = [&](int x, int c) { return std::lround(read.at(x, 0, c) * 255.0f); };
    EXPECT_EQ(code(0, 0), 0);
    // ACES(0.18) = 0.266899 -> sRGB 1.055 * 0.266899^(1/2.4) - 0.055 = 0.553458 -> 141.13 -> 141
    EXPECT_EQ(code(1, 0), 141);
    EXPECT_EQ(code(2, 0), 255);
    EXPECT_EQ(code(3, 0), 0);  // NaN never reaches the preview as garbage
    // ACES(0.5) = 0.5 (1.285) / (0.5 (1.805) + 0.14) = 0.6425 / 1.0425 = 0.616307
    //   -> 1.055 * 0.616307^(1/2.4) - 0.055 = 0.807319 -> 205.87 -> 206
    EXPECT_EQ(code(1, 1), 206);
}

TEST(PngWriter, ClampCurveGivesPlainSrgbCodes) {
    const TempDir dir;
    Image image(2, 1, {"R", "G", "B"});
    image.at(0, 0, 0) = 0.5f;
    image.at(1, 0, 2) = 1.0f;
    writePreviewPng(dir.file("c.png"), image, {0.0, ToneCurve::Clamp});
    const Image read = readImage(dir.file("c.png"), {ColorEncoding::Linear});
    EXPECT_EQ(std::lround(read.at(0, 0, 0) * 255.0f), 188);
    EXPECT_EQ(std::lround(read.at(1, 0, 2) * 255.0f), 255);
    EXPECT_EQ(std::lround(read.at(1, 0, 0) * 255.0f), 0);
}

TEST(PngWriter, UnwritableLocationIsAnIoErrorAndLeavesNoFile) {
    const TempDir dir;
    std::ofstream(dir.file("file")) << "x";
    const std::string target = dir.file("file/p.png");
    try {
        writePreviewPng(target, Image(1, 1, {"R", "G", "B"}));
        FAIL() << "expected an IoError";
    } catch (const IoError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(target + ": ", 0), 0u) << e.what();
    }
    EXPECT_EQ(TempDir::list(dir.path()), std::set<std::string>{"file"});
}

TEST(PngWriter, RejectsPixelsThatDoNotMatchTheSize) {
    const TempDir dir;
    EXPECT_THROW(writePng(dir.file("p.png"), 2, 2, 3, std::vector<std::uint8_t>(11)), IoError);
    EXPECT_THROW(writePng(dir.file("p.png"), 1, 1, 5, std::vector<std::uint8_t>(5)), IoError);
    EXPECT_THROW(writePreviewPng(dir.file("p.png"), Image(1, 1, {"R", "G"})), IoError);
    EXPECT_TRUE(TempDir::list(dir.path()).empty());
}

}  // namespace
}  // namespace versor
