#include "renderer/image/atomic_file.h"

#include <sys/stat.h>

#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "renderer/core/error.h"
#include "tests/unit/image/temp_dir.h"

namespace versor {
namespace {

using test::TempDir;

std::string readAll(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeText(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

TEST(AtomicFile, TargetAppearsOnlyOnCommit) {
    const TempDir dir;
    const std::string target = dir.file("frame.exr");
    {
        AtomicFile file(target);
        file.write("hello", 5);
        EXPECT_FALSE(std::filesystem::exists(target));
        EXPECT_TRUE(std::filesystem::exists(file.temporaryPath()));
        EXPECT_EQ(file.temporaryPath().parent_path(), dir.path());
        EXPECT_NE(file.temporaryPath().extension(), ".exr");
        file.commit();
    }
    EXPECT_EQ(readAll(target), "hello");
    EXPECT_EQ(TempDir::list(dir.path()), std::set<std::string>{"frame.exr"});
}

TEST(AtomicFile, AbandonedWriteKeepsTheOldTargetAndRemovesTheTemporary) {
    const TempDir dir;
    const std::string target = dir.file("frame.exr");
    writeText(target, "old frame");
    {
        AtomicFile file(target);
        file.write("half a new fr", 13);
    }  // destroyed without commit, as when an exception unwinds
    EXPECT_EQ(readAll(target), "old frame");
    EXPECT_EQ(TempDir::list(dir.path()), std::set<std::string>{"frame.exr"});
}

TEST(AtomicFile, SeekRewritesEarlierBytesAcrossTheBuffer) {
    const TempDir dir;
    const std::string target = dir.file("data.bin");
    // Larger than the internal buffer, so some bytes are on disk before the seek.
    std::string expected(200000, 'a');
    {
        AtomicFile file(target);
        file.write(expected.data(), 100000);
        file.write(expected.data() + 100000, 100000);
        EXPECT_EQ(file.tell(), 200000u);
        file.seek(10);
        file.write("XYZ", 3);
        file.seek(150000);
        file.write("Q", 1);
        EXPECT_EQ(file.tell(), 150001u);
        file.commit();
    }
    expected.replace(10, 3, "XYZ");
    expected[150000] = 'Q';
    EXPECT_EQ(readAll(target), expected);
}

TEST(AtomicFile, CreatesMissingParentDirectories) {
    const TempDir dir;
    const std::string target = dir.file("a/b/c/frame.exr");
    AtomicFile file(target);
    file.write("x", 1);
    file.commit();
    EXPECT_EQ(readAll(target), "x");
}

TEST(AtomicFile, UncreatableParentIsAnIoErrorNamingTheTarget) {
    const TempDir dir;
    writeText(dir.file("plain"), "a file, not a directory");
    const std::string target = dir.file("plain/sub/frame.exr");
    try {
        AtomicFile file(target);
        FAIL() << "expected an IoError";
    } catch (const IoError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(target + ": cannot create directory", 0), 0u) << e.what();
    }
    EXPECT_EQ(TempDir::list(dir.path()), std::set<std::string>{"plain"});
}

TEST(AtomicFile, TargetThatBecameAFolderIsRefusedAtCommitAndTheTemporaryRemoved) {
    const TempDir dir;
    const std::string target = dir.file("taken");
    AtomicFile file(target);
    file.write("x", 1);
    std::filesystem::create_directory(target);
    writeText(dir.file("taken/inside"), "keep me");
    EXPECT_THROW(file.commit(), IoError);
    EXPECT_EQ(TempDir::list(dir.path()), std::set<std::string>{"taken"});
    EXPECT_EQ(readAll(dir.file("taken/inside")), "keep me");
    EXPECT_THROW(file.write("y", 1), IoError);
}

TEST(AtomicFile, RefusesATargetThatIsNotARegularFileBeforeCreatingAnything) {
    const TempDir dir;
    ASSERT_EQ(::mkfifo(dir.file("pipe.exr").c_str(), 0600), 0);
    std::filesystem::create_symlink("pipe.exr", dir.file("link.exr"));
    EXPECT_THROW(AtomicFile{dir.file("pipe.exr")}, IoError);
    EXPECT_THROW(AtomicFile{dir.file("link.exr")}, IoError);
    EXPECT_THROW(AtomicFile{"/dev/null"}, IoError);
    EXPECT_EQ(TempDir::list(dir.path()), (std::set<std::string>{"link.exr", "pipe.exr"}));
    EXPECT_TRUE(std::filesystem::is_fifo(dir.file("pipe.exr")));
}

TEST(AtomicFile, RefusesATargetThatBecameALinkBeforeTheRename) {
    const TempDir dir;
    writeText(dir.file("elsewhere"), "keep me");
    const std::string target = dir.file("frame.exr");
    AtomicFile file(target);
    file.write("x", 1);
    std::filesystem::create_symlink("elsewhere", target);
    EXPECT_THROW(file.commit(), IoError);
    EXPECT_TRUE(std::filesystem::is_symlink(target));
    EXPECT_EQ(readAll(dir.file("elsewhere")), "keep me");
    EXPECT_EQ(TempDir::list(dir.path()), (std::set<std::string>{"elsewhere", "frame.exr"}));
}

}  // namespace
}  // namespace versor
