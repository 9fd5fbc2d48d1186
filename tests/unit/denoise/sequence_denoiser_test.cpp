#include "renderer/denoise/sequence_denoiser.h"

#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "renderer/core/error.h"
#include "renderer/denoise/denoise_channels.h"
#include "renderer/denoise/nfor_denoiser.h"
#include "renderer/image/exr_header_reader.h"
#include "renderer/image/exr_writer.h"
#include "renderer/image/image_reader.h"
#include "tests/unit/image/temp_dir.h"

namespace versor {
namespace {

using test::TempDir;

// A still frame with every channel the temporal denoiser reads (noise that differs per frame
// and half), numbered `number` in its header, written to `path`.
void writeSequenceFrame(const std::string& path, int number, bool withMotion = true) {
    std::vector<std::string> names = {"R", "G", "B", "A"};
    for (const std::string& name : denoiseInputChannels()) names.push_back(name);
    if (withMotion)
        for (const std::string& name : motionChannels()) names.push_back(name);
    Image image(16, 12, names);
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            for (int c = 0; c < image.channelCount(); ++c) {
                const std::string& name = names[std::size_t(c)];
                const float noise = float((x * 7 + y * 13 + c * 5 + number * 11) % 17) / 17.0f - 0.5f;
                float value = 0.5f + 0.05f * float(x / 4);
                if (name.starts_with("half")) value += 0.05f * noise * (name[4] == 'A' ? 1.0f : -1.0f);
                if (name.starts_with("variance.")) value = 1e-3f;
                if (name.starts_with("motion")) value = 0.0f;
                image.at(x, y, c) = value;
            }
        }
    }
    ExrWriteOptions options;
    options.attributes["frame"] = number;
    writeExr(path, image, options);
}

std::string headerText(const std::string& path, const char* name) {
    const ExrHeader header = readExrHeader(path);
    const auto value = header.attributes.find(name);
    return value == header.attributes.end() ? "" : std::get<std::string>(value->second);
}

TEST(SequenceDenoiser, AGapInTheFrameNumbersEndsAFramesNeighbours) {
    const TempDir dir;
    std::vector<std::string> paths;
    for (const int number : {1, 2, 3, 5}) {
        paths.push_back(dir.file(fmt::format("f{}.exr", number)));
        writeSequenceFrame(paths.back(), number);
    }
    std::vector<std::size_t> done;
    SequenceDenoiseCallbacks callbacks;
    callbacks.frameDone = [&](const SequenceDenoisedFrame& frame, std::size_t count) {
        EXPECT_EQ(count, 4u);
        EXPECT_NE(frame.written, nullptr);
        done.push_back(frame.index);
    };
    ASSERT_TRUE(denoiseSequenceFiles(paths, paths, {}, callbacks));
    EXPECT_EQ(done, (std::vector<std::size_t>{0, 1, 2, 3}));
    EXPECT_EQ(headerText(paths[0], "versor:denoiser"), kTemporalDenoiserName);
    EXPECT_EQ(headerText(paths[0], "versor:denoiseFrames"), "1-3");
    EXPECT_EQ(headerText(paths[1], "versor:denoiseFrames"), "1-3");
    EXPECT_EQ(headerText(paths[2], "versor:denoiseFrames"), "1-3");
    EXPECT_EQ(headerText(paths[3], "versor:denoiseFrames"), "5-5");
}

TEST(SequenceDenoiser, DenoisingTheFramesAgainGivesTheSameBits) {
    const TempDir dir;
    std::vector<std::string> paths, again;
    for (int number = 1; number <= 4; ++number) {
        paths.push_back(dir.file(fmt::format("f{}.exr", number)));
        again.push_back(dir.file(fmt::format("g{}.exr", number)));
        writeSequenceFrame(paths.back(), number);
    }
    ASSERT_TRUE(denoiseSequenceFiles(paths, paths, {}));
    ASSERT_TRUE(denoiseSequenceFiles(paths, again, {}));
    for (std::size_t i = 0; i < paths.size(); ++i) {
        const Image once = readImage(paths[i]), twice = readImage(again[i]);
        EXPECT_EQ(once, twice) << paths[i];
        // The neighbours changed the colour: it is not the frame denoised alone.
        const RgbPlanes alone = denoiseFrame(denoiseInputOf(once, 0));
        int changed = 0;
        for (int y = 0; y < once.height(); ++y)
            for (int x = 0; x < once.width(); ++x)
                changed += once.at(x, y, 0) != alone[0][std::size_t(y * once.width() + x)] ? 1 : 0;
        EXPECT_GT(changed, once.width() * once.height() / 2) << paths[i];
    }
}

TEST(SequenceDenoiser, AFrameWithoutTheMotionIsAnErrorNamingItAndWhatItLacks) {
    const TempDir dir;
    const std::vector<std::string> paths = {dir.file("a.exr"), dir.file("b.exr")};
    writeSequenceFrame(paths[0], 1);
    writeSequenceFrame(paths[1], 2, false);
    try {
        denoiseSequenceFiles(paths, paths, {});
        FAIL() << "no error";
    } catch (const IoError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find(paths[1]), std::string::npos) << message;
        EXPECT_NE(message.find("motion.X, motion.Y, motionNext.X, motionNext.Y"), std::string::npos) << message;
    }
    // Nothing was written: the first frame needs the second, which failed.
    EXPECT_EQ(headerText(paths[0], "versor:denoiser"), "");
}

}  // namespace
}  // namespace versor
