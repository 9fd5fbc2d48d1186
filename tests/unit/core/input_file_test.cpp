#include "renderer/core/input_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>

#include "tests/unit/image/temp_dir.h"

namespace versor {
namespace {

std::string reasonFor(const std::string& path, std::uintmax_t maxBytes = kMaxJsonInputBytes) {
    try {
        readInputFile(path, maxBytes);
    } catch (const InputFileError& e) {
        EXPECT_EQ(std::string(e.what()), path + ": " + e.reason());
        return e.reason();
    }
    return "read without an error";
}

TEST(InputFile, ReadsARegularFileWhole) {
    const test::TempDir dir;
    std::ofstream(dir.file("scene.json"), std::ios::binary) << "{\"a\": 1}\n";
    EXPECT_EQ(readInputFile(dir.file("scene.json"), 100), "{\"a\": 1}\n");
    EXPECT_NO_THROW(requireRegularFile(dir.file("scene.json")));
}

// Each of these would block (a FIFO) or be read until memory runs out (/dev/zero) if opened.
TEST(InputFile, RefusesWhatIsNotARegularFileBeforeReading) {
    const test::TempDir dir;
    ASSERT_EQ(::mkfifo(dir.file("fifo").c_str(), 0600), 0);
    EXPECT_EQ(reasonFor(dir.file("fifo")), "not a regular file (a FIFO)");
    EXPECT_EQ(reasonFor("/dev/zero"), "not a regular file (a character device)");
    EXPECT_EQ(reasonFor("/dev/urandom"), "not a regular file (a character device)");
    EXPECT_EQ(reasonFor(dir.path().string()), "not a regular file (a directory)");
    try {
        requireRegularFile(dir.file("fifo"));
        ADD_FAILURE() << "a FIFO passed requireRegularFile";
    } catch (const InputFileError& e) {
        EXPECT_EQ(e.reason(), "not a regular file (a FIFO)");
    }
}

TEST(InputFile, RefusesAFileAboveTheLimitSayingBothSizes) {
    const test::TempDir dir;
    std::ofstream(dir.file("big.obj"), std::ios::binary) << std::string(3000, 'v');
    EXPECT_EQ(reasonFor(dir.file("big.obj"), 2048),
              "the file is 2.9 KiB, more than the 2.0 KiB an input of this kind may have");
    EXPECT_EQ(readInputFile(dir.file("big.obj"), 3000).size(), 3000u);
}

TEST(InputFile, AMissingFileSaysSo) {
    const test::TempDir dir;
    EXPECT_EQ(reasonFor(dir.file("absent.json")), "No such file or directory");
}

TEST(InputFile, FormatsByteCountsForPeople) {
    EXPECT_EQ(formatBytes(512), "512 bytes");
    EXPECT_EQ(formatBytes(std::uintmax_t(3) << 29), "1.5 GiB");
    EXPECT_EQ(formatBytes(std::uintmax_t(96) << 30), "96.0 GiB");
}

}  // namespace
}  // namespace versor
