// Keeping a batch report on disk up to date without making the render wait for the disk. Each
// rewrite syncs the file and its folder (milliseconds, benchmarks/README.md; a server round
// trip or more on a shared file system), so rewrites run on a background thread, one at a time
// and in order. A request while one runs replaces the one waiting: only the newest state
// matters, so however fast the frames finish, the report on disk is at most one rewrite behind
// the run, never a time interval behind it.
#pragma once

#include <future>
#include <mutex>
#include <optional>
#include <string>

#include "renderer/batch/batch_report.h"

namespace versor {

class ReportWriter {
public:
    /// Writes to `path` (BatchReport::write: atomically).
    explicit ReportWriter(std::string path) : m_path(std::move(path)) {}
    /// Waits for the rewrites asked for (their errors are lost: wait() reports them).
    ~ReportWriter();

    ReportWriter(const ReportWriter&) = delete;
    ReportWriter& operator=(const ReportWriter&) = delete;

    /// Has `report` (a copy) written soon, after the rewrite running, if any. Throws the IoError
    /// of an earlier rewrite that failed. Called from one thread.
    void request(const BatchReport& report);
    /// Waits until every report asked for is on disk; throws the IoError of one that failed.
    void wait();

private:
    void writeUntilNoneIsWaiting();

    const std::string m_path;
    std::mutex m_mutex;
    std::optional<BatchReport> m_waiting;  // the newest report not yet being written
    bool m_writing = false;                // a writeUntilNoneIsWaiting() loop runs
    std::future<void> m_loop;
};

}  // namespace versor
