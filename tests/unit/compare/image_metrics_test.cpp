// The comparison metrics on constructed images whose answers are known by hand.
#include "renderer/compare/image_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "renderer/core/error.h"

namespace versor {
namespace {

const std::vector<std::string> kRgb{"R", "G", "B"};

Image filled(int w, int h, float value) {
    Image image(w, h, {"R", "G", "B"});
    for (float& v : image.data()) v = value;
    return image;
}

TEST(ImageMetrics, IdenticalImagesHaveNoError) {
    const Image a = filled(4, 3, 0.5f);
    const ImageMetrics m = compareImages(a, a, kRgb);
    EXPECT_EQ(m.meanAbsoluteError, 0.0);
    EXPECT_EQ(m.relativeMse, 0.0);
    EXPECT_TRUE(std::isinf(m.psnr));
    EXPECT_EQ(m.meanRelativeBias, 0.0);
}

TEST(ImageMetrics, KnownAnswersForOneChangedPixel) {
    const Image reference = filled(2, 2, 1.0f);
    Image test = reference;
    test.at(1, 0, 0) = 3.0f;  // one value of 12 off by 2
    const ImageMetrics m = compareImages(test, reference, kRgb);
    EXPECT_DOUBLE_EQ(m.meanAbsoluteError, 2.0 / 12);
    EXPECT_DOUBLE_EQ(m.rootMeanSquareError, std::sqrt(4.0 / 12));
    // idiff's peak: the largest value of either image (3), not 1.
    EXPECT_DOUBLE_EQ(m.psnr, 20 * std::log10(3.0 / std::sqrt(4.0 / 12)));
    EXPECT_DOUBLE_EQ(m.relativeMse, 4.0 / (1.0 + kRelativeMseEpsilon) / 12);
    EXPECT_EQ(m.maxAbsoluteError, 2.0);
    EXPECT_EQ(m.maxX, 1);
    EXPECT_EQ(m.maxY, 0);
    EXPECT_EQ(m.maxChannel, "R");
    EXPECT_DOUBLE_EQ(m.meanRelativeBias, 14.0 / 12 - 1);
}

TEST(ImageMetrics, RelativeMseWeighsByTheReferenceBrightness) {
    // The same absolute error counts 100 times less on a reference 10 times brighter.
    const ImageMetrics dim = compareImages(filled(2, 2, 1.1f), filled(2, 2, 1.0f), kRgb);
    const ImageMetrics bright = compareImages(filled(2, 2, 10.1f), filled(2, 2, 10.0f), kRgb);
    EXPECT_NEAR(dim.relativeMse / bright.relativeMse, (100 + kRelativeMseEpsilon) / (1 + kRelativeMseEpsilon), 1e-3);
}

TEST(ImageMetrics, OnlyTheChosenChannelsCount) {
    const Image reference = filled(1, 1, 0.0f);
    Image test = reference;
    test.at(0, 0, 2) = 1.0f;
    const std::vector<std::string> rg{"R", "G"};
    EXPECT_EQ(compareImages(test, reference, rg).maxAbsoluteError, 0.0);
    EXPECT_EQ(compareImages(test, reference, kRgb).maxAbsoluteError, 1.0);
}

TEST(ImageMetrics, PsnrPeakIsOneForImagesWithinTheUnitRange) {
    const ImageMetrics m = compareImages(filled(2, 2, 0.6f), filled(2, 2, 0.5f), kRgb);
    EXPECT_NEAR(m.psnr, 20.0, 1e-5);  // RMSE 0.1 against a peak of 1
}

TEST(ImageMetrics, NonFiniteValuesMatchOnlyTheirOwnKind) {
    Image reference = filled(2, 1, 1.0f);
    Image test = reference;
    reference.at(0, 0, 0) = test.at(0, 0, 0) = std::nanf("");
    reference.at(0, 0, 1) = test.at(0, 0, 1) = INFINITY;
    const ImageMetrics same = compareImages(test, reference, kRgb);
    EXPECT_EQ(same.maxAbsoluteError, 0.0);
    EXPECT_EQ(same.nonFiniteMismatches, 0u);
    test.at(1, 0, 2) = -INFINITY;
    const ImageMetrics different = compareImages(test, reference, kRgb);
    EXPECT_TRUE(std::isinf(different.maxAbsoluteError));
    EXPECT_EQ(different.nonFiniteMismatches, 1u);
    EXPECT_EQ(different.maxX, 1);
    EXPECT_EQ(different.maxChannel, "B");
    EXPECT_TRUE(std::isfinite(different.meanAbsoluteError));
}

TEST(ImageMetrics, MismatchedImagesAreErrors) {
    EXPECT_THROW(compareImages(filled(2, 2, 0), filled(2, 3, 0), kRgb), Error);
    const std::vector<std::string> z{"Z"};
    EXPECT_THROW(compareImages(filled(2, 2, 0), filled(2, 2, 0), z), Error);
}

}  // namespace
}  // namespace versor
