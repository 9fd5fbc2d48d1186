// Claims: one holder at a time, stale claims detected by age and by a dead process, refreshed
// while held, removed on release, and a stale claim taken over by exactly one of many workers
// racing for it (threads of one process, and separate processes).
#include "renderer/batch/frame_claim.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include "tests/unit/image/temp_dir.h"

namespace versor {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

// A claim file as another worker would have left it, its modification time `age` ago.
void plantClaim(const fs::path& path, const std::string& host, std::int64_t pid, std::chrono::seconds age,
                const std::string& bootId = "other-boot") {
    std::ofstream(path) << fmt::format(R"({{"host": "{}", "boot_id": "{}", "pid": {}, "started": "then"}})", host,
                                       bootId, pid)
                        << "\n";
    timespec times[2];
    clock_gettime(CLOCK_REALTIME, &times[0]);
    times[0].tv_sec -= age.count();
    times[1] = times[0];
    ASSERT_EQ(::utimensat(AT_FDCWD, path.c_str(), times, 0), 0);
}

double mtimeOf(const fs::path& path) {
    struct stat info {};
    ::stat(path.c_str(), &info);
    return double(info.st_mtim.tv_sec) + 1e-9 * double(info.st_mtim.tv_nsec);
}

// The pid of a process that has just exited.
std::int64_t deadPid() {
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    ::waitpid(child, nullptr, 0);
    return child;
}

TEST(FrameClaim, OnlyOneHolderUntilReleased) {
    test::TempDir dir;
    const fs::path frame = dir.path() / "out/shot.0012.exr";
    ClaimAttempt first = FrameClaim::acquire(frame, {});
    ASSERT_TRUE(first.claim);
    EXPECT_EQ(first.claim->path(), dir.path() / "out/.shot.0012.exr.1.claim");
    EXPECT_TRUE(fs::exists(first.claim->path()));
    EXPECT_TRUE(first.takenOver.empty());

    const ClaimAttempt second = FrameClaim::acquire(frame, {});
    EXPECT_FALSE(second.claim);
    EXPECT_EQ(second.holder.pid, ::getpid());
    EXPECT_EQ(second.holder.host, currentClaimHolder().host);

    first.claim->release();
    EXPECT_EQ(test::TempDir::list(dir.path() / "out"), std::set<std::string>{}) << "release leaves no claim file";
    EXPECT_TRUE(FrameClaim::acquire(frame, {}).claim);
}

// Opening a FIFO for reading would wait for a writer forever: it is read as an unreadable
// record, and like one it is judged by its age alone (fresh, so it holds the frame).
TEST(FrameClaim, AFifoUnderAClaimsNameIsJudgedWithoutBeingOpened) {
    test::TempDir dir;
    const fs::path frame = dir.path() / "out/shot.0001.exr";
    fs::create_directories(frame.parent_path());
    ASSERT_EQ(::mkfifo(claimPath(frame, 1).c_str(), 0600), 0);
    const std::vector<ClaimFile> claims = inspectClaims(frame, {});
    ASSERT_EQ(claims.size(), 1u);
    EXPECT_EQ(claims[0].state, ClaimState::Live);
    EXPECT_FALSE(FrameClaim::acquire(frame, {}).claim);
}

TEST(FrameClaim, AFreshClaimOfAnotherMachineHoldsTheFrame) {
    test::TempDir dir;
    const fs::path frame = dir.path() / "f.exr";
    plantClaim(claimPath(frame, 1), "elsewhere", 1234, 5s);
    ClaimSettings settings;
    settings.timeout = 60s;
    const ClaimAttempt attempt = FrameClaim::acquire(frame, settings);
    EXPECT_FALSE(attempt.claim);
    EXPECT_EQ(attempt.holder.describe(), "elsewhere pid 1234 since then");
}

TEST(FrameClaim, AClaimNotRefreshedWithinTheTimeoutIsTakenOver) {
    test::TempDir dir;
    const fs::path frame = dir.path() / "f.exr";
    plantClaim(claimPath(frame, 1), "elsewhere", 1234, 30s);
    ClaimSettings settings;
    settings.timeout = 20s;
    const std::vector<ClaimFile> before = inspectClaims(frame, settings);
    ASSERT_EQ(before.size(), 1u);
    EXPECT_EQ(before[0].state, ClaimState::StaleByAge);

    ClaimAttempt attempt = FrameClaim::acquire(frame, settings);
    ASSERT_TRUE(attempt.claim);
    EXPECT_EQ(attempt.claim->generation(), 2u);
    ASSERT_EQ(attempt.takenOver.size(), 1u);
    EXPECT_EQ(attempt.takenOver[0].holder.host, "elsewhere");
    attempt.claim.reset();
    EXPECT_EQ(test::TempDir::list(dir.path()), std::set<std::string>{}) << "the stale claim goes with the new one";
}

TEST(FrameClaim, AClaimOfADeadProcessOnThisMachineIsStaleAtOnce) {
    test::TempDir dir;
    const fs::path frame = dir.path() / "f.exr";
    const ClaimHolder self = currentClaimHolder();
    plantClaim(claimPath(frame, 1), self.host, deadPid(), 0s, self.bootId);
    const std::vector<ClaimFile> claims = inspectClaims(frame, {});
    ASSERT_EQ(claims.size(), 1u);
    EXPECT_EQ(claims[0].state, ClaimState::StaleDeadProcess);
    EXPECT_TRUE(FrameClaim::acquire(frame, {}).claim);

    // The same pid on another machine (another boot id) is judged by age only: still live.
    const fs::path other = dir.path() / "g.exr";
    plantClaim(claimPath(other, 1), self.host, deadPid(), 0s, "another-boot");
    EXPECT_EQ(inspectClaims(other, {})[0].state, ClaimState::Live);
    // A leftover that names this very process but is not one it holds is stale too.
    const fs::path mine = dir.path() / "h.exr";
    plantClaim(claimPath(mine, 1), self.host, ::getpid(), 0s, self.bootId);
    EXPECT_EQ(inspectClaims(mine, {})[0].state, ClaimState::StaleDeadProcess);
}

TEST(FrameClaim, AHeldClaimIsRefreshedSoItNeverGoesStale) {
    test::TempDir dir;
    const fs::path frame = dir.path() / "f.exr";
    ClaimSettings settings;
    settings.timeout = 400ms;
    settings.refreshInterval = 50ms;
    const ClaimAttempt attempt = FrameClaim::acquire(frame, settings);
    ASSERT_TRUE(attempt.claim);
    const double created = mtimeOf(attempt.claim->path());
    std::this_thread::sleep_for(700ms);
    EXPECT_GT(mtimeOf(attempt.claim->path()), created + 0.4);
    const std::vector<ClaimFile> claims = inspectClaims(frame, settings);
    ASSERT_EQ(claims.size(), 1u);
    EXPECT_EQ(claims[0].state, ClaimState::Live);
    EXPECT_FALSE(attempt.claim->supersededByOther());
}

TEST(FrameClaim, ManyThreadsRacingForOneStaleClaimGiveExactlyOneWinner) {
    test::TempDir dir;
    ClaimSettings settings;
    settings.timeout = 10s;
    for (int round = 0; round < 40; ++round) {
        const fs::path frame = dir.path() / fmt::format("f{}.exr", round);
        plantClaim(claimPath(frame, 1), "elsewhere", 1, 60s);
        constexpr int kThreads = 8;
        std::atomic<int> ready{0};
        std::vector<std::unique_ptr<FrameClaim>> won(kThreads);
        std::vector<std::thread> threads;
        for (int t = 0; t < kThreads; ++t)
            threads.emplace_back([&, t] {
                ++ready;
                while (ready.load() < kThreads) std::this_thread::yield();
                won[t] = FrameClaim::acquire(frame, settings).claim;
            });
        for (std::thread& thread : threads) thread.join();
        int winners = 0;
        for (const auto& claim : won) winners += claim != nullptr;
        ASSERT_EQ(winners, 1) << "round " << round;
    }
}

TEST(FrameClaim, ManyProcessesRacingForOneStaleClaimGiveExactlyOneWinner) {
    test::TempDir dir;
    const fs::path frame = dir.path() / "f.exr";
    plantClaim(claimPath(frame, 1), "elsewhere", 1, 600s);
    constexpr int kProcesses = 6;
    int results[2], release[2];
    ASSERT_EQ(::pipe(results), 0);
    ASSERT_EQ(::pipe(release), 0);
    std::vector<pid_t> children;
    for (int p = 0; p < kProcesses; ++p) {
        const pid_t child = ::fork();
        if (child == 0) {
            ::close(results[0]);
            ::close(release[1]);
            ClaimSettings settings;
            settings.timeout = 60s;
            ClaimAttempt attempt = FrameClaim::acquire(frame, settings);
            const char won = attempt.claim ? 'W' : 'L';
            [[maybe_unused]] auto w = ::write(results[1], &won, 1);
            char ignored;
            [[maybe_unused]] auto r = ::read(release[0], &ignored, 1);  // hold it until every process has tried
            ::_exit(0);
        }
        children.push_back(child);
    }
    ::close(results[1]);
    ::close(release[0]);
    int winners = 0, answers = 0;
    char answer;
    while (answers < kProcesses && ::read(results[0], &answer, 1) == 1) {
        ++answers;
        winners += answer == 'W';
    }
    ::close(release[1]);
    for (const pid_t child : children) ::waitpid(child, nullptr, 0);
    ::close(results[0]);
    EXPECT_EQ(answers, kProcesses);
    EXPECT_EQ(winners, 1);
}

TEST(FrameClaim, ANewerClaimMeansThisOneWasSuperseded) {
    test::TempDir dir;
    const fs::path frame = dir.path() / "f.exr";
    ClaimAttempt attempt = FrameClaim::acquire(frame, {});
    ASSERT_TRUE(attempt.claim);
    plantClaim(claimPath(frame, 2), "elsewhere", 99, 0s);
    EXPECT_TRUE(attempt.claim->supersededByOther());
    attempt.claim->release();
    // Only its own file goes: the newer claim belongs to the other worker.
    EXPECT_EQ(test::TempDir::list(dir.path()), std::set<std::string>{".f.exr.2.claim"});
}

}  // namespace
}  // namespace versor
