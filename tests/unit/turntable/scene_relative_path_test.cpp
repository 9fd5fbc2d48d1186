#include "renderer/turntable/scene_relative_path.h"

#include <gtest/gtest.h>

#include "tests/unit/image/temp_dir.h"

namespace versor {
namespace {

namespace fs = std::filesystem;

TEST(PathSeenFrom, ClimbsFromTheFolderToAPathBesideIt) {
    test::TempDir dir;
    EXPECT_EQ(pathSeenFrom(dir.path() / "box.obj", dir.path() / "renders/box-turntable"), "../../box.obj");
    EXPECT_EQ(pathSeenFrom(dir.path() / "shots/frames/p.###.exr", dir.path() / "shots"), "frames/p.###.exr");
}

TEST(PathSeenFrom, TakesRelativePathsFromTheCurrentFolder) {
    test::TempDir dir;
    const fs::path before = fs::current_path();
    fs::current_path(dir.path());
    const std::string seen = pathSeenFrom("models/two_parts.obj", "shots");
    const std::string fromHere = pathSeenFrom("box.obj", "");
    fs::current_path(before);
    EXPECT_EQ(seen, "../models/two_parts.obj");
    EXPECT_EQ(fromHere, "box.obj");
}

TEST(PathSeenFrom, IsAbsoluteWhenOnlyTheRootIsShared) {
    test::TempDir dir;
    // From a folder two levels below the root, /usr/share/x would be ../../usr/share/x: absolute is clearer.
    EXPECT_EQ(pathSeenFrom("/usr/share/sky.exr", dir.path() / "scene"), "/usr/share/sky.exr");
}

}  // namespace
}  // namespace versor
