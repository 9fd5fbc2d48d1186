#include "renderer/core/output_target.h"

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "renderer/core/error.h"
#include "renderer/core/run_inputs.h"
#include "tests/unit/image/temp_dir.h"

namespace versor {
namespace {

using test::TempDir;

// The message checkOutputTarget throws for `path`, or "" when it lets it through.
std::string refusal(const std::string& path) {
    try {
        checkOutputTarget(path);
    } catch (const IoError& e) {
        return e.what();
    }
    return "";
}

void writeText(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

TEST(OutputTarget, MissingFilesAndRegularFilesOfOursMayBeWritten) {
    const TempDir dir;
    EXPECT_EQ(refusal(dir.file("new.exr")), "");
    EXPECT_EQ(refusal(dir.file("missing/folder/new.exr")), "");
    writeText(dir.file("old.exr"), "old");
    EXPECT_EQ(refusal(dir.file("old.exr")), "");
}

TEST(OutputTarget, RefusesWhatIsNotARegularFile) {
    const TempDir dir;
    EXPECT_EQ(refusal("/dev/null"),
              "/dev/null: exists and is a character device, not a regular file; Versor replaces "
              "only regular files");
    ASSERT_EQ(::mkfifo(dir.file("pipe.exr").c_str(), 0600), 0);
    EXPECT_NE(refusal(dir.file("pipe.exr")).find("pipe.exr: exists and is a FIFO"), std::string::npos);
    std::filesystem::create_directory(dir.file("folder.exr"));
    EXPECT_NE(refusal(dir.file("folder.exr")).find("folder.exr: exists and is a directory"), std::string::npos);
}

TEST(OutputTarget, RefusesASymbolicLinkWhateverItPointsTo) {
    const TempDir dir;
    writeText(dir.file("target.exr"), "target");
    std::filesystem::create_symlink("target.exr", dir.file("link.exr"));
    std::filesystem::create_symlink("absent.exr", dir.file("dangling.exr"));
    EXPECT_NE(refusal(dir.file("link.exr")).find("link.exr: is a symbolic link"), std::string::npos);
    EXPECT_NE(refusal(dir.file("dangling.exr")).find("dangling.exr: is a symbolic link"), std::string::npos);
}

TEST(OutputTarget, RefusesAnInputOfTheRunByDeviceAndInodeNotByName) {
    const TempDir dir;
    const std::string input = dir.file("scene.json");
    writeText(input, "{}");
    writeText(dir.file("other.exr"), "other");
    ASSERT_EQ(::link(input.c_str(), dir.file("hard-link.exr").c_str()), 0);
    EXPECT_EQ(refusal(input), "");
    registerRunInput(input);
    EXPECT_EQ(refusal(input), input + ": is an input of this run; refusing to overwrite it");
    EXPECT_EQ(refusal(dir.file("hard-link.exr")),
              dir.file("hard-link.exr") + ": is an input of this run (" + input + "); refusing to overwrite it");
    EXPECT_NE(refusal((dir.path() / "." / "scene.json").string()), "");
    EXPECT_EQ(refusal(dir.file("other.exr")), "");
}

TEST(OutputTarget, AnInputWhoseNameNoLongerNamesItNoLongerCounts) {
    // Once an input is deleted its inode may be given to a new file, which is not the input.
    // Deterministically: the input's inode under another name, its own name gone.
    const TempDir dir;
    const std::string input = dir.file("texture.png");
    writeText(input, "png");
    registerRunInput(input);
    std::filesystem::rename(input, dir.file("frame.exr"));
    EXPECT_EQ(runInputAt(dir.file("frame.exr")), std::nullopt);
    EXPECT_EQ(refusal(dir.file("frame.exr")), "");
}

}  // namespace
}  // namespace versor
