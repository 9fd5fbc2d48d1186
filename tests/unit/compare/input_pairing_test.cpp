// Pairing files, frame patterns and folders into (frame, test, reference) pairs.
#include "renderer/compare/input_pairing.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "renderer/core/error.h"
#include "tests/unit/image/temp_dir.h"

namespace versor {
namespace {

void touch(const std::filesystem::path& path) {
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path) << "x";
}

TEST(InputPairing, PatternsMatchByFrameNumberWhateverThePadding) {
    test::TempDir dir;
    for (const char* name : {"out/a.0001.exr", "out/a.0002.exr", "out/.a.0003.exr.1-1.tmp", "out/b.0001.exr"})
        touch(dir.path() / name);
    for (const char* name : {"ref/a.001.exr", "ref/a.003.exr"}) touch(dir.path() / name);
    const std::vector<ComparePair> pairs = pairInputs(dir.file("out/a.####.exr"), dir.file("ref/a.###.exr"));
    ASSERT_EQ(pairs.size(), 3u);
    EXPECT_EQ(pairs[0].frame, 1);
    EXPECT_EQ(pairs[0].testPath, dir.file("out/a.0001.exr"));
    EXPECT_EQ(pairs[0].referencePath, dir.file("ref/a.001.exr"));
    EXPECT_EQ(pairs[1].frame, 2);
    EXPECT_EQ(pairs[1].referencePath, "");  // the reference lacks frame 2
    EXPECT_EQ(pairs[2].frame, 3);
    EXPECT_EQ(pairs[2].testPath, "");  // and the test frame 3 (the temporary is not a frame)
    EXPECT_EQ(pairs[2].label, "a.003.exr");
}

TEST(InputPairing, FoldersMatchByRelativeNameAndSequencesByFrame) {
    test::TempDir dir;
    for (const char* name : {"A/still.exr", "A/shots/s.01.exr", "A/notes.txt", "A/.hidden/x.exr"})
        touch(dir.path() / name);
    for (const char* name : {"B/still.exr", "B/shots/s.0001.exr", "B/extra.png"}) touch(dir.path() / name);
    const std::vector<ComparePair> pairs = pairInputs(dir.file("A"), dir.file("B"));
    ASSERT_EQ(pairs.size(), 3u);
    EXPECT_EQ(pairs[0].label, "extra.png");
    EXPECT_EQ(pairs[0].testPath, "");
    EXPECT_EQ(pairs[1].label, "shots/s.01.exr");
    EXPECT_EQ(pairs[1].frame, 1);
    EXPECT_EQ(pairs[1].referencePath, dir.file("B/shots/s.0001.exr"));
    EXPECT_EQ(pairs[2].label, "still.exr");
    EXPECT_FALSE(pairs[2].frame);
}

TEST(InputPairing, ANameEndingInADigitIsNotAFrame) {
    test::TempDir dir;
    for (const char* name : {"A/light5.exr", "A/shot_07.exr", "A/0003.exr"}) touch(dir.path() / name);
    for (const char* name : {"B/light05.exr", "B/shot_0007.exr", "B/3.exr"}) touch(dir.path() / name);
    const std::vector<ComparePair> pairs = pairInputs(dir.file("A"), dir.file("B"));
    ASSERT_EQ(pairs.size(), 4u);
    EXPECT_EQ(pairs[0].label, "0003.exr");
    EXPECT_EQ(pairs[0].frame, 3);
    EXPECT_EQ(pairs[0].referencePath, dir.file("B/3.exr"));
    // light5 and light05 are two different files, not frame 5 of one sequence.
    EXPECT_EQ(pairs[1].label, "light05.exr");
    EXPECT_EQ(pairs[1].testPath, "");
    EXPECT_FALSE(pairs[1].frame);
    EXPECT_EQ(pairs[2].label, "light5.exr");
    EXPECT_EQ(pairs[2].referencePath, "");
    EXPECT_EQ(pairs[3].label, "shot_07.exr");
    EXPECT_EQ(pairs[3].frame, 7);
    EXPECT_EQ(pairs[3].referencePath, dir.file("B/shot_0007.exr"));
}

TEST(InputPairing, BadInputsAreErrorsNamingThePath) {
    test::TempDir dir;
    touch(dir.path() / "a.exr");
    EXPECT_THROW(pairInputs(dir.file("a.exr"), dir.file("missing.exr")), IoError);
    EXPECT_THROW(pairInputs(dir.file("a.exr"), dir.path().string()), Error);
    EXPECT_THROW(pairInputs(dir.file("none/a.####.exr"), dir.file("a.####.exr")), IoError);
    std::filesystem::create_directories(dir.path() / "E1");
    std::filesystem::create_directories(dir.path() / "E2");
    EXPECT_THROW(pairInputs(dir.file("E1"), dir.file("E2")), Error);
    EXPECT_TRUE(isFramePattern("r/a.%04d.exr"));
    EXPECT_FALSE(isFramePattern("r#1/a.exr"));
}

}  // namespace
}  // namespace versor
