#include "renderer/image/display_transform.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "renderer/core/error.h"
#include "renderer/image/srgb.h"

namespace versor {
namespace {

// A grey 1-row image of `values`, through `view` at `exposure`, as 8-bit codes of the R channel.
std::vector<int> greyCodes(const std::vector<float>& values, DisplayView view, double exposure = 0.0) {
    Image image(int(values.size()), 1, {"R", "G", "B"});
    for (std::size_t i = 0; i < values.size(); ++i)
        for (int c = 0; c < 3; ++c) image.at(int(i), 0, c) = values[i];
    const DisplayPixels display = toDisplay(image, {view, exposure}, DisplayAlpha::Drop);
    const std::vector<std::uint8_t> codes = displayCodes8(display.values);
    std::vector<int> red;
    for (std::size_t i = 0; i < values.size(); ++i) red.push_back(codes[i * 3]);
    return red;
}

TEST(DisplayTransform, ViewNamesReadBack) {
    EXPECT_EQ(parseDisplayView("standard"), DisplayView::Standard);
    EXPECT_EQ(parseDisplayView("filmic"), DisplayView::Filmic);
    EXPECT_EQ(parseDisplayView("Filmic"), std::nullopt);
    EXPECT_EQ(displayViewName(DisplayView::Filmic), "filmic");
    EXPECT_EQ(DisplayOptions{}.view, DisplayView::Filmic);
}

TEST(DisplayTransform, StandardViewGivesTheExactSrgbCodes) {
    EXPECT_EQ(greyCodes({0.18f, 1.0f, 0.5f, 0.001f}, DisplayView::Standard), (std::vector<int>{118, 255, 188, 3}));
    // Every code: the linear value at the centre of code k comes back as k (within float error
    // the half-code margin is never crossed).
    std::vector<float> centres;
    for (int k = 0; k < 256; ++k) centres.push_back(float(srgbToLinear(k / 255.0)));
    const std::vector<int> codes = greyCodes(centres, DisplayView::Standard);
    for (int k = 0; k < 256; ++k) EXPECT_EQ(codes[std::size_t(k)], k) << "code " << k;
}

TEST(DisplayTransform, StandardViewClipsAndCleansBadValues) {
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    EXPECT_EQ(greyCodes({2.0f, 1000.0f, inf, -1.0f, -inf, nan}, DisplayView::Standard),
              (std::vector<int>{255, 255, 255, 0, 0, 0}));
}

TEST(DisplayTransform, FilmicViewIsMonotoneAndRollsHighlightsOff) {
    std::vector<float> ramp;
    for (int i = -40; i <= 40; ++i) ramp.push_back(std::exp2(float(i) / 4.0f));  // 2^-10 .. 2^10
    Image image(int(ramp.size()), 1, {"R", "G", "B"});
    for (std::size_t i = 0; i < ramp.size(); ++i)
        for (int c = 0; c < 3; ++c) image.at(int(i), 0, c) = ramp[i];
    const DisplayPixels display = toDisplay(image, {DisplayView::Filmic, 0.0}, DisplayAlpha::Drop);
    for (std::size_t i = 1; i < ramp.size(); ++i)
        EXPECT_GE(display.values[i * 3], display.values[(i - 1) * 3]) << "at " << ramp[i];
    // Mid-grey sits in the lower middle of the code range; 1, 2 and 4 are not clipped (the
    // standard view makes them all 255) and each is brighter than the last; far highlights are white.
    const std::vector<int> codes = greyCodes({0.18f, 1.0f, 2.0f, 4.0f, 1000.0f}, DisplayView::Filmic);
    EXPECT_GT(codes[0], 80);
    EXPECT_LT(codes[0], 100);
    EXPECT_LT(codes[1], 255);
    EXPECT_LT(codes[1], codes[2]);
    EXPECT_LT(codes[2], codes[3]);
    EXPECT_LT(codes[3], 255);
    EXPECT_EQ(codes[4], 255);
    EXPECT_EQ(greyCodes({0.0f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()},
                        DisplayView::Filmic),
              (std::vector<int>{0, 0, 255}));
}

TEST(DisplayTransform, OneStopOfExposureIsTwiceTheLight) {
    const std::vector<float> values = {0.01f, 0.09f, 0.3f, 1.5f, 7.0f};
    std::vector<float> doubled;
    for (float v : values) doubled.push_back(2.0f * v);
    for (const DisplayView view : {DisplayView::Standard, DisplayView::Filmic}) {
        EXPECT_EQ(greyCodes(values, view, 1.0), greyCodes(doubled, view, 0.0));
        EXPECT_EQ(greyCodes(doubled, view, -1.0), greyCodes(values, view, 0.0));
    }
    EXPECT_EQ(greyCodes({0.09f}, DisplayView::Standard, 1.0), (std::vector<int>{118}));
}

TEST(DisplayTransform, AlphaIsKeptStraightOrDropped) {
    Image image(2, 1, {"R", "G", "B", "A"});
    for (int c = 0; c < 3; ++c) image.at(0, 0, c) = 0.09f;  // 0.18 premultiplied by 0.5
    image.at(0, 0, 3) = 0.5f;
    image.at(1, 0, 0) = 0.3f;  // alpha 0: nothing to show
    const DisplayOptions standard{DisplayView::Standard, 0.0};
    const DisplayPixels kept = toDisplay(image, standard, DisplayAlpha::Keep);
    ASSERT_EQ(kept.channels, 4);
    EXPECT_EQ(displayCodes8(kept.values), (std::vector<std::uint8_t>{118, 118, 118, 128, 0, 0, 0, 0}));
    const DisplayPixels dropped = toDisplay(image, standard, DisplayAlpha::Drop);
    ASSERT_EQ(dropped.channels, 3);
    EXPECT_EQ(displayCodes8(dropped.values), (std::vector<std::uint8_t>{85, 85, 85, 149, 0, 0}));
}

TEST(DisplayTransform, SixteenBitCodesRoundToNearest) {
    EXPECT_EQ(displayCodes16(std::vector<float>{0.0f, 0.5f, 1.0f, 2.0f, -1.0f}),
              (std::vector<std::uint16_t>{0, 32768, 65535, 65535, 0}));
}

TEST(DisplayTransform, BadExposureAndColourlessImagesAreRefused) {
    const Image image(1, 1, {"R", "G", "B"});
    EXPECT_THROW(toDisplay(image, {DisplayView::Filmic, std::nan("")}, DisplayAlpha::Drop), Error);
    EXPECT_THROW(toDisplay(image, {DisplayView::Filmic, std::numeric_limits<double>::infinity()}, DisplayAlpha::Drop),
                 Error);
    EXPECT_THROW(toDisplay(Image(1, 1, {"R", "G"}), {}, DisplayAlpha::Drop), Error);
}

std::string checkMessage(std::string_view text) {
    try {
        checkOcioConfig(text, "my.ocio");
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(DisplayTransform, ShippedConfigIsValidWithBothViews) {
    EXPECT_EQ(checkMessage(shippedOcioConfig()), "(no error)");
    EXPECT_NE(shippedOcioConfig().find("ocio_profile_version: 2.1"), std::string_view::npos);
}

TEST(DisplayTransform, ABrokenConfigIsAnErrorNamingIt) {
    EXPECT_EQ(checkMessage("").rfind("my.ocio: not a usable OpenColorIO config: ", 0), 0u) << checkMessage("");
    EXPECT_EQ(checkMessage("ocio_profile_version: [").rfind("my.ocio: not a usable OpenColorIO config: ", 0), 0u);
    std::string withoutFilmic(shippedOcioConfig());
    const std::string view = "    - !<View> {name: filmic, colorspace: sRGB Filmic}\n";
    ASSERT_NE(withoutFilmic.find(view), std::string::npos);
    withoutFilmic.erase(withoutFilmic.find(view), view.size());
    withoutFilmic.replace(withoutFilmic.find("active_views: [standard, filmic]"),
                          std::string_view("active_views: [standard, filmic]").size(), "active_views: [standard]");
    EXPECT_EQ(checkMessage(withoutFilmic), "my.ocio: the display \"sRGB\" has no view \"filmic\"");
}

}  // namespace
}  // namespace versor
