// --background's forms: transparent, linear R,G,B and sRGB hex, and every bad value refused as a
// command-line error that says what was expected and what was found.
#include <gtest/gtest.h>

#include <string>

#include "renderer/core/usage_error.h"
#include "renderer/image/srgb.h"
#include "renderer/turntable/turntable_background.h"

namespace versor {
namespace {

using Kind = TurntableBackground::Kind;

TEST(TurntableBackground, TransparentIsAKindOfItsOwn) {
    EXPECT_EQ(parseTurntableBackground("transparent").kind, Kind::Transparent);
}

TEST(TurntableBackground, ThreeNumbersAreALinearColour) {
    const TurntableBackground background = parseTurntableBackground("0.2,0.25, 1e-1");
    EXPECT_EQ(background.kind, Kind::Color);
    EXPECT_EQ(background.color, (Rgb{0.2f, 0.25f, 0.1f}));
    EXPECT_EQ(parseTurntableBackground("0,0,3").color, (Rgb{0, 0, 3}));
}

TEST(TurntableBackground, HexIsSrgbDecodedToLinear) {
    const TurntableBackground background = parseTurntableBackground("#3366fF");
    EXPECT_EQ(background.kind, Kind::Color);
    EXPECT_EQ(background.color, (Rgb{float(srgbToLinear(0x33 / 255.0)), float(srgbToLinear(0x66 / 255.0)), 1.0f}));
    EXPECT_EQ(parseTurntableBackground("#36f").color, background.color);
}

TEST(TurntableBackground, BadValuesSayWhatWasExpectedAndFound) {
    for (const std::string bad :
         {"", "none", "0.2,0.2", "0.2,0.2,0.2,0.2", "-0.1,0,0", "1,2,x", "#12345", "#ggg", "336699", "nan,0,0"}) {
        try {
            parseTurntableBackground(bad);
            FAIL() << "no error for \"" << bad << "\"";
        } catch (const UsageError& e) {
            const std::string message = e.what();
            EXPECT_NE(message.find("--background: expected transparent, a linear colour R,G,B"), std::string::npos)
                << message;
            EXPECT_NE(message.find("found \"" + bad + "\""), std::string::npos) << message;
        }
    }
    try {
        parseTurntableBackground("1e39,0,0");
        FAIL() << "no error";
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("too large"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace versor
