#include "renderer/farm/captured_process.h"

#include <gtest/gtest.h>

#include "renderer/core/error.h"

namespace versor {
namespace {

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

TEST(RunCaptured, ThrowsForAProgramThatCannotStart) {
    EXPECT_THROW(runCaptured("/nonexistent/sbatch", {}), Error);
}

}  // namespace
}  // namespace versor
