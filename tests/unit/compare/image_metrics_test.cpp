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
    EXPECT_DOUBLE_EQ(m.psnr, 10 * std::log10(12.0 / 4));
    EXPECT_DOUBLE_EQ(m.relativeMse, 4.0 / (1.0 + kRelativeMseEpsilon) / 12);
    EXPECT_EQ(m.maxAbsoluteError, 2.0);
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

TEST(ImageMetrics, MismatchedImagesAreErrors) {
    EXPECT_THROW(compareImages(filled(2, 2, 0), filled(2, 3, 0), kRgb), Error);
    const std::vector<std::string> z{"Z"};
    EXPECT_THROW(compareImages(filled(2, 2, 0), filled(2, 2, 0), z), Error);
}

}  // namespace
}  // namespace versor
