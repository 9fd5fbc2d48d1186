#include "renderer/batch/report_writer.h"

namespace versor {

ReportWriter::~ReportWriter() {
    try {
        wait();
    } catch (...) {
        // A destructor must not throw; the run's last wait() is where a failure is reported.
    }
}

void ReportWriter::request(const BatchReport& report) {
    std::unique_lock lock(m_mutex);
    if (m_writing) {
        m_waiting = report;  // the running loop takes it next
        return;
    }
    lock.unlock();
    // No loop runs: the one before, if any, has ended (clearing m_writing was its last act).
    // Collect its failure before anything new is asked for.
    if (m_loop.valid()) m_loop.get();
    lock.lock();
    m_waiting = report;
    m_writing = true;
    lock.unlock();
    m_loop = std::async(std::launch::async, [this] { writeUntilNoneIsWaiting(); });
}

void ReportWriter::wait() {
    if (m_loop.valid()) m_loop.get();
}

void ReportWriter::writeUntilNoneIsWaiting() {
    for (;;) {
        std::optional<BatchReport> report;
        {
            const std::lock_guard lock(m_mutex);
            if (!m_waiting) {
                m_writing = false;
                return;
            }
            report = std::move(m_waiting);
            m_waiting.reset();
        }
        try {
            report->write(m_path);
        } catch (...) {
            const std::lock_guard lock(m_mutex);
            m_waiting.reset();
            m_writing = false;
            throw;
        }
    }
}

}  // namespace versor
