// The contact sheet lays transparent frames over a checkerboard, so that a shadow caught as
// alpha shows on the sheet; opaque frames are left to the bit.
#include <gtest/gtest.h>

#include "renderer/image/image.h"
#include "renderer/turntable/contact_sheet.h"

namespace versor {
namespace {

Image rgba(float r, float a) {
    Image image(2 * kCheckerSize, 1, {"R", "G", "B", "A"});
    for (int x = 0; x < image.width(); ++x) {
        for (int c = 0; c < 3; ++c) image.at(x, 0, c) = r;
        image.at(x, 0, 3) = a;
    }
    return image;
}

TEST(ContactSheetCheckerboard, TransparentPixelsShowTheChecksThroughTheirAlpha) {
    Image image = rgba(0.0f, 0.0f);
    layOverCheckerboard(image);
    EXPECT_EQ(image.at(0, 0, 0), 0.1f);             // the first square
    EXPECT_EQ(image.at(kCheckerSize, 0, 1), 0.2f);  // the next one
    // A caught shadow of opacity 0.5 over a transparent background (RGB 0): half the checks.
    Image shadow = rgba(0.0f, 0.5f);
    layOverCheckerboard(shadow);
    EXPECT_EQ(shadow.at(0, 0, 2), 0.05f);
    EXPECT_EQ(shadow.at(kCheckerSize, 0, 2), 0.1f);
}

TEST(ContactSheetCheckerboard, OpaquePixelsAndFramesWithoutAlphaStayAsTheyAre) {
    Image opaque = rgba(0.37f, 1.0f);
    layOverCheckerboard(opaque);
    EXPECT_EQ(opaque, rgba(0.37f, 1.0f));
    Image noAlpha(3, 1, {"R", "G", "B"});
    noAlpha.at(1, 0, 1) = 0.25f;
    const Image before = noAlpha;
    layOverCheckerboard(noAlpha);
    EXPECT_EQ(noAlpha, before);
}

}  // namespace
}  // namespace versor
