// Job lists: the job file grammar (comments, quotes, options before or after the scene), paths
// relative to the job file, folders and globs, and errors that name the line.
#include "renderer/batch/job_list.h"

#include <gtest/gtest.h>

#include <fstream>

#include "renderer/batch/batch_error.h"
#include "tests/unit/image/temp_dir.h"

namespace versor {
namespace {

void touch(const std::filesystem::path& path) {
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path) << "{}";
}

// A message's start, shown whole when it differs.
#define EXPECT_THAT_STARTS(text, start) EXPECT_TRUE((text).starts_with(start)) << (text)

std::string errorOf(const std::string& text, const std::filesystem::path& base) {
    try {
        parseJobList(text, "jobs.txt", base);
    } catch (const BatchInputError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(JobList, ParsesScenesWithOverridesRelativeToTheJobFile) {
    test::TempDir dir;
    touch(dir.path() / "scenes/a.json");
    touch(dir.path() / "scenes/with space.json");
    const std::string text =
        "# nightly\n"
        "\n"
        "scenes/a.json --frames 1-24x2 --spp 16   # half the frames\n"
        "--resolution=32x24 \"scenes/with space.json\" -o out/ws.####.exr\n"
        "   scenes/a.json\r\n";
    const std::vector<BatchJob> jobs = parseJobList(text, "jobs.txt", dir.path());
    ASSERT_EQ(jobs.size(), 3u);
    EXPECT_EQ(jobs[0].scenePath, (dir.path() / "scenes/a.json").string());
    EXPECT_EQ(jobs[0].origin, "jobs.txt:3");
    EXPECT_EQ(*jobs[0].overrides.frames, "1-24x2");
    EXPECT_EQ(*jobs[0].overrides.samplesPerPixel, 16);
    EXPECT_EQ(jobs[1].scenePath, (dir.path() / "scenes/with space.json").string());
    EXPECT_EQ(jobs[1].origin, "jobs.txt:4");
    EXPECT_EQ(*jobs[1].overrides.resolution, (Resolution{32, 24}));
    EXPECT_EQ(*jobs[1].overrides.output, (dir.path() / "out/ws.####.exr").string());
    EXPECT_EQ(jobs[2].origin, "jobs.txt:5");
    EXPECT_TRUE(jobs[2].overrides.empty());
}

TEST(JobList, ExpandsFoldersAndGlobsSorted) {
    test::TempDir dir;
    touch(dir.path() / "s/b.json");
    touch(dir.path() / "s/a.json");
    touch(dir.path() / "s/notes.txt");
    touch(dir.path() / "s/c.glb");
    touch(dir.path() / "s/d.gltf");
    const std::vector<BatchJob> jobs = parseJobList("s --spp 2\ns/*.json\n", "jobs.txt", dir.path());
    ASSERT_EQ(jobs.size(), 6u);
    EXPECT_EQ(jobs[0].scenePath, (dir.path() / "s/a.json").string());
    EXPECT_EQ(jobs[1].scenePath, (dir.path() / "s/b.json").string());
    EXPECT_EQ(*jobs[1].overrides.samplesPerPixel, 2);
    // A folder stands for its glTF files too.
    EXPECT_EQ(jobs[2].scenePath, (dir.path() / "s/c.glb").string());
    EXPECT_EQ(jobs[3].scenePath, (dir.path() / "s/d.gltf").string());
    EXPECT_EQ(jobs[5].scenePath, (dir.path() / "s/b.json").string());
    EXPECT_FALSE(jobs[5].overrides.samplesPerPixel);
    EXPECT_EQ(expandScenePath((dir.path() / "s/?.json").string()).size(), 2u);
}

TEST(JobList, ErrorsNameTheLineAndWhatWasFound) {
    test::TempDir dir;
    touch(dir.path() / "a.json");
    const std::filesystem::path base = dir.path();
    EXPECT_EQ(errorOf("a.json\n\nmissing.json --spp 4\n", base),
              "jobs.txt:3: " + (base / "missing.json").string() + ": no such scene file");
    EXPECT_EQ(errorOf("a.json --spp 0\n", base),
              "jobs.txt:1: --spp: expected an integer from 1 to 16777216, found \"0\"");
    EXPECT_EQ(errorOf("# x\na.json --spp\n", base),
              "jobs.txt:2: --spp: expected a value after it, found the end of the line");
    EXPECT_THAT_STARTS(errorOf("a.json --sample 4\n", base), "jobs.txt:1: unknown option \"--sample");
    EXPECT_THAT_STARTS(errorOf("a.json a.json\n", base), "jobs.txt:1: expected one scene per line, found a se");
    EXPECT_EQ(errorOf("--spp 4\n", base), "jobs.txt:1: expected a scene file on this line, found only options");
    EXPECT_EQ(errorOf("\"a.json\n", base), "jobs.txt:1: the quote \" at column 1 is never closed");
    EXPECT_THAT_STARTS(errorOf("a.json --resolution 8\n", base), "jobs.txt:1: --resolution: expected");
    EXPECT_NE(errorOf("a.json --frames 5-1\n", base).find("jobs.txt:1: --frames \"5-1\""), std::string::npos);
    EXPECT_EQ(errorOf("# only a comment\n\n", base), "jobs.txt: expected at least one scene, found none");
    EXPECT_EQ(errorOf("nothing/*.json\n", base),
              "jobs.txt:1: " + (base / "nothing/*.json").string() + ": no scene file matches this pattern");
}

TEST(JobList, AGltfLineChoosesItsSceneCameraAnimationAndFps) {
    test::TempDir dir;
    touch(dir.path() / "shots/walk.glb");
    touch(dir.path() / "shots/a.json");
    const std::vector<BatchJob> jobs = parseJobList(
        "shots/walk.glb --camera \"Side view\" --animation=1 --gltf-scene Main --fps 30\n", "jobs.txt", dir.path());
    ASSERT_EQ(jobs.size(), 1u);
    const GltfChoices choices = jobs[0].overrides.gltfChoicesFor(jobs[0].scenePath);
    EXPECT_EQ(choices.camera, "Side view");
    EXPECT_EQ(choices.animation, "1");
    EXPECT_EQ(choices.scene, "Main");
    EXPECT_EQ(choices.framesPerSecond, 30.0);
    EXPECT_EQ(jobs[0].overrides.toString(), "--gltf-scene Main --camera \"Side view\" --animation 1 --fps 30");

    const std::filesystem::path base = dir.path();
    EXPECT_EQ(errorOf("shots/walk.glb --fps 0\n", base),
              "jobs.txt:1: --fps: expected frames per second from 0.001 to 10000, such as 24, found \"0\"");
    EXPECT_EQ(errorOf("shots/walk.glb --camera=\n", base),
              "jobs.txt:1: --camera: expected a name or an index in the glTF file, found nothing");
    // For a JSON scene the choices mean nothing: refused, as `versor render` refuses them.
    EXPECT_EQ(errorOf("\nshots/a.json --animation Walk\n", base),
              "jobs.txt:2: --animation applies to glTF files (.gltf, .glb), and " + (base / "shots/a.json").string() +
                  " is a scene file");
    // A folder's JSON scene among its glTF files, likewise.
    EXPECT_THAT_STARTS(errorOf("shots --fps 12\n", base), "jobs.txt:1: --fps applies to glTF files");
}

TEST(JobList, ReadJobFileNamesAMissingFile) {
    test::TempDir dir;
    EXPECT_THROW(readJobFile(dir.file("nope.txt")), BatchInputError);
    touch(dir.path() / "a.json");
    std::ofstream(dir.path() / "jobs.txt") << "a.json --seed 3\n";
    const std::vector<BatchJob> jobs = readJobFile(dir.file("jobs.txt"));
    ASSERT_EQ(jobs.size(), 1u);
    EXPECT_EQ(jobs[0].origin, dir.file("jobs.txt") + ":1");
    EXPECT_EQ(*jobs[0].overrides.seed, 3u);
}

}  // namespace
}  // namespace versor
