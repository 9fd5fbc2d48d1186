#include "renderer/sequence/stale_temporaries.h"

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "renderer/core/this_machine.h"
#include "tests/unit/image/temp_dir.h"

namespace versor {
namespace {

using test::TempDir;
namespace fs = std::filesystem;

// The pid of a process of ours that has ended (and been reaped).
std::int64_t deadPid() {
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    int status = 0;
    ::waitpid(child, &status, 0);
    return child;
}

struct Leftovers {
    TempDir dir;
    OutputPattern pattern = OutputPattern::parse(dir.file("shot.####.exr"));

    std::string touch(const std::string& name, std::chrono::hours age = std::chrono::hours(0)) {
        std::ofstream(dir.file(name)) << "x";
        fs::last_write_time(dir.file(name), fs::file_time_type::clock::now() - age);
        return name;
    }
    std::set<std::string> names() const { return TempDir::list(dir.path()); }
};

TEST(StaleTemporaries, ThoseOfADeadProcessOnThisMachineGoAtOnce) {
    Leftovers f;
    const std::string dead = f.touch(fmt::format(".shot.0001.exr.{}-{}-0.tmp", thisMachineToken(), deadPid()));
    const std::string live = f.touch(fmt::format(".shot.0002.exr.{}-{}-0.tmp", thisMachineToken(), ::getppid()));
    const std::string mine = f.touch(fmt::format(".shot.0003.exr.{}-{}-0.tmp", thisMachineToken(), ::getpid()));
    EXPECT_EQ(removeStaleTemporaries(f.pattern), std::vector<fs::path>{f.dir.path() / dead});
    EXPECT_EQ(f.names(), (std::set<std::string>{live, mine}));
}

TEST(StaleTemporaries, AnotherMachinesOrAnOlderNamesGoOnlyWhenUntouchedForTheStaleAge) {
    Leftovers f;
    const std::string freshElsewhere = f.touch(".shot.0001.exr.0badcafe-77-0.tmp");
    const std::string oldElsewhere = f.touch(".shot.0002.exr.0badcafe-77-0.tmp", std::chrono::hours(1));
    const std::string freshOlderName = f.touch(".shot.0003.exr.77-0.tmp");
    const std::string oldOlderName = f.touch(".shot.0004.exr.77-0.tmp", std::chrono::hours(1));
    const std::vector<fs::path> removed = removeStaleTemporaries(f.pattern, std::chrono::minutes(2));
    EXPECT_EQ(removed, (std::vector<fs::path>{f.dir.path() / oldElsewhere, f.dir.path() / oldOlderName}));
    EXPECT_EQ(f.names(), (std::set<std::string>{freshElsewhere, freshOlderName}));
    // A longer stale age keeps what a shorter one would remove.
    f.touch(oldElsewhere, std::chrono::hours(1));
    EXPECT_TRUE(removeStaleTemporaries(f.pattern, std::chrono::hours(2)).empty());
}

TEST(StaleTemporaries, NothingButTheTemporariesOfThePatternsFramesIsEverRemoved) {
    Leftovers f;
    const std::set<std::string> kept = {
        f.touch(".other.0001.exr.77-0.tmp", std::chrono::hours(1)),  // another sequence's
        f.touch(".shot.001.exr.77-0.tmp", std::chrono::hours(1)),    // not a name the pattern gives
        f.touch(".shot.0001.exr.tmp", std::chrono::hours(1)),        // not the writer's form
        f.touch("shot.0001.exr", std::chrono::hours(1)),             // a frame
        f.touch(fmt::format(".shot.0002.png.{}-{}-0.tmp", thisMachineToken(), deadPid())),  // a preview's
    };
    EXPECT_TRUE(removeStaleTemporaries(f.pattern, std::chrono::minutes(2)).empty());
    EXPECT_EQ(f.names(), kept);
}

}  // namespace
}  // namespace versor
