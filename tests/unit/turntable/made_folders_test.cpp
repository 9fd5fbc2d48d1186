#include "renderer/turntable/made_folders.h"

#include <gtest/gtest.h>

#include <fstream>

#include "renderer/core/error.h"
#include "tests/unit/image/temp_dir.h"

namespace versor {
namespace {

namespace fs = std::filesystem;

TEST(MadeFolders, RemovesTheFoldersItMadeUnlessKept) {
    test::TempDir dir;
    fs::create_directories(dir.path() / "renders");
    {
        MadeFolders folders;
        folders.make(dir.path() / "renders/box-turntable/frames");
        folders.make(dir.path() / "shots");
        std::ofstream(dir.path() / "renders/box-turntable/frames/box.0001.exr") << "partial";
        EXPECT_TRUE(fs::is_directory(dir.path() / "renders/box-turntable/frames"));
    }
    // What was there before stays; every folder made goes, with what was written into it.
    EXPECT_TRUE(fs::is_directory(dir.path() / "renders"));
    EXPECT_FALSE(fs::exists(dir.path() / "renders/box-turntable"));
    EXPECT_FALSE(fs::exists(dir.path() / "shots"));
}

TEST(MadeFolders, KeepsThemOnceToldTo) {
    test::TempDir dir;
    {
        MadeFolders folders;
        folders.make(dir.path() / "a/b");
        folders.keep();
    }
    EXPECT_TRUE(fs::is_directory(dir.path() / "a/b"));
}

TEST(MadeFolders, LeavesAFolderThatWasAlreadyThere) {
    test::TempDir dir;
    fs::create_directories(dir.path() / "existing");
    { MadeFolders().make(dir.path() / "existing"); }
    EXPECT_TRUE(fs::is_directory(dir.path() / "existing"));
}

TEST(MadeFolders, RefusesAFolderUnderAFileNamingIt) {
    test::TempDir dir;
    std::ofstream(dir.path() / "file") << "x";
    MadeFolders folders;
    try {
        folders.make(dir.path() / "file/sub");
        FAIL() << "no error for a folder under a file";
    } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find((dir.path() / "file/sub").string()), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("cannot create the folder"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace versor
