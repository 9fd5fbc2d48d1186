// The warning sink: formatting, dropping exact repeats, whole writes, installation.
#include "renderer/core/warnings.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <thread>
#include <vector>

namespace versor {
namespace {

Diagnostic located(std::string message) {
    return {Severity::Warning, "t.json", 2, 3, "/a", std::move(message), "  1.5,"};
}

TEST(WarningSink, FormatsLikeAnErrorWithTheWordWarning) {
    CollectingWarningSink sink;
    sink.report(located("rounded"));
    ASSERT_EQ(sink.texts().size(), 1u);
    EXPECT_EQ(sink.texts()[0], "t.json:2:3: warning: /a: rounded\n    2 |   1.5,\n      |   ^");
    EXPECT_EQ(sink.warnings()[0].message, "rounded");
}

TEST(WarningSink, DropsExactRepeats) {
    CollectingWarningSink sink;
    sink.report(located("first"));
    sink.report(located("second"));
    sink.report(located("first"));
    Diagnostic elsewhere = located("first");
    elsewhere.line = 3;  // the same words at another place are a different warning
    sink.report(elsewhere);
    EXPECT_EQ(sink.texts().size(), 3u);
    EXPECT_EQ(sink.droppedRepeats(), 1u);
}

TEST(WarningSink, ConcurrentReportsAreAllKeptWholeAndDeduplicated) {
    CollectingWarningSink sink;
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t) {
        threads.emplace_back([&sink] {
            for (int i = 0; i < 500; ++i) sink.report(located("warning " + std::to_string(i)));
        });
    }
    for (std::thread& thread : threads) thread.join();
    EXPECT_EQ(sink.texts().size(), 500u);
    EXPECT_EQ(sink.droppedRepeats(), 1500u);
}

TEST(StreamWarningSink, WritesEachWarningAsOneLineBlock) {
    std::FILE* file = std::tmpfile();
    ASSERT_NE(file, nullptr);
    {
        StreamWarningSink sink(file);
        sink.report(located("one"));
        sink.report(located("one"));
        sink.report(Diagnostic{Severity::Warning, "", 0, 0, "", "two", ""});
    }
    std::rewind(file);
    std::string written;
    char buffer[256];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, file)) > 0;) written.append(buffer, n);
    std::fclose(file);
    EXPECT_EQ(written, "t.json:2:3: warning: /a: one\n    2 |   1.5,\n      |   ^\nwarning: two\n");
}

TEST(ScopedWarningSink, InstallsAndRestores) {
    WarningSink& outer = currentWarningSink();
    CollectingWarningSink first;
    CollectingWarningSink second;
    {
        const ScopedWarningSink installFirst(first);
        {
            const ScopedWarningSink installSecond(second);
            warn("to second");
        }
        warn("to first");
        // warn(Diagnostic) marks whatever it is given as a warning.
        warn(Diagnostic{Severity::Error, "", 0, 0, "", "forced", ""});
    }
    EXPECT_EQ(&currentWarningSink(), &outer);
    EXPECT_EQ(second.texts(), (std::vector<std::string>{"warning: to second"}));
    EXPECT_EQ(first.texts(), (std::vector<std::string>{"warning: to first", "warning: forced"}));
}

}  // namespace
}  // namespace versor
