#include "renderer/core/process_runner.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "renderer/core/error.h"
#include "tests/unit/image/temp_dir.h"

namespace versor {
namespace {

std::string readText(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

TEST(RunCaptured, KeepsBothStreamsAndTheStatus) {
    const CapturedProcess run = runCaptured("/bin/sh", {"-c", "echo out; echo err >&2; exit 3"});
    EXPECT_EQ(run.out, "out\n");
    EXPECT_EQ(run.err, "err\n");
    EXPECT_EQ(run.status, 3);
    EXPECT_FALSE(run.succeeded());
    EXPECT_EQ(run.describeExit(), "exit status 3");
}

TEST(RunCaptured, ReportsASignal) {
    const CapturedProcess run = runCaptured("/bin/sh", {"-c", "kill -9 $$"});
    EXPECT_EQ(run.signal, 9);
    EXPECT_EQ(run.describeExit(), "killed by signal 9");
}

TEST(RunCaptured, ThrowsForAProgramThatCannotStart) { EXPECT_THROW(runCaptured("/nonexistent/sbatch", {}), Error); }

TEST(RunProcess, AppendsBothStreamsToTheLogAndReadsNothing) {
    test::TempDir dir;
    const std::filesystem::path log = dir.path() / "run.log";
    std::ofstream(log) << "before\n";
    // `cat` would wait for input were stdin not /dev/null.
    const ProcessExit exit = runProcess("/bin/sh", {"-c", "echo out; echo err >&2; cat; exit 2"}, log);
    EXPECT_EQ(exit.status, 2);
    EXPECT_EQ(exit.describeExit(), "exit status 2");
    EXPECT_EQ(readText(log), "before\nout\nerr\n");
}

TEST(RunProcess, ThrowsForAProgramThatCannotStart) {
    test::TempDir dir;
    EXPECT_THROW(runProcess("/nonexistent/ffmpeg", {}, dir.path() / "run.log"), Error);
}

TEST(FindProgram, TakesTheFirstExecutableFileOnTheSearchPath) {
    test::TempDir dir;
    const std::filesystem::path first = dir.path() / "first", second = dir.path() / "second";
    std::filesystem::create_directories(first / "tool");  // a folder of that name is not a program
    std::filesystem::create_directories(second);
    std::ofstream(second / "tool") << "#!/bin/sh\n";
    EXPECT_FALSE(findProgram("tool", first.string() + ":" + second.string()));
    std::filesystem::permissions(second / "tool", std::filesystem::perms::owner_exec,
                                 std::filesystem::perm_options::add);
    EXPECT_EQ(findProgram("tool", first.string() + ":" + second.string()), second / "tool");
    EXPECT_FALSE(findProgram("tool", ""));
}

}  // namespace
}  // namespace versor
