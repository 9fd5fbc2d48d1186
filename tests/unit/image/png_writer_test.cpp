#include "renderer/image/png_writer.h"

#include <fstream>
#include <vector>

#include <gtest/gtest.h>

#include "renderer/core/error.h"
#include "renderer/image/srgb.h"
#include "tests/unit/image/temp_dir.h"

namespace versor {
namespace {

using test::TempDir;

TEST(Srgb, CodesRoundToNearest) {
    EXPECT_EQ(linearToSrgb8(0.0), 0);
    EXPECT_EQ(linearToSrgb8(1.0), 255);
    // 1.055 * 0.5^(1/2.4) - 0.055 = 0.735357, * 255 = 187.52 -> 188
    EXPECT_EQ(linearToSrgb8(0.5), 188);
    // The linear segment: 12.92 * 0.001 * 255 = 3.29 -> 3
    EXPECT_EQ(linearToSrgb8(0.001), 3);
}

TEST(PngWriter, UnwritableLocationIsAnIoErrorAndLeavesNoFile) {
    const TempDir dir;
    std::ofstream(dir.file("file")) << "x";
    const std::string target = dir.file("file/p.png");
    try {
        writePng(target, 1, 1, 3, std::vector<std::uint8_t>(3));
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
    EXPECT_TRUE(TempDir::list(dir.path()).empty());
}

}  // namespace
}  // namespace versor
