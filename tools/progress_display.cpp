#include "tools/progress_display.h"

#include <unistd.h>
#include <cstdio>

#include <fmt/core.h>

#include "renderer/core/duration_text.h"
#include "renderer/core/seconds_since.h"

namespace versor::tools {

ProgressDisplay::ProgressDisplay(std::string label, bool enabled)
    : m_label(std::move(label)), m_enabled(enabled), m_terminal(isatty(fileno(stderr)) != 0),
      m_start(std::chrono::steady_clock::now()), m_lastDraw(m_start) {}

void ProgressDisplay::update(int done, int total) {
    if (!m_enabled || total <= 0) return;
    const auto now = std::chrono::steady_clock::now();
    const int percent = done * 100 / total;
    const double elapsed = std::chrono::duration<double>(now - m_start).count();
    const double eta = done > 0 ? elapsed * (total - done) / done : 0.0;
    if (m_terminal) {
        // Redraw at most 10 times a second, and always at the end.
        if (done != total && now - m_lastDraw < std::chrono::milliseconds(100)) return;
        constexpr int kWidth = 30;
        const int filled = done * kWidth / total;
        fmt::print(stderr, "\r{} [{}{}] {:3d}%  {} elapsed, {} left   ", m_label, std::string(filled, '='),
                   std::string(kWidth - filled, ' '), percent, formatSeconds(elapsed), formatSeconds(eta));
        std::fflush(stderr);
        m_drawn = true;
    } else {
        // Nothing for the first 5 seconds (a short frame of a sequence gets its one summary line
        // alone), then a line every 25% or at most every 10 seconds, so logs stay short.
        if (elapsed < 5.0) return;
        const bool quarter = percent / 25 != m_lastPercent / 25;
        if (!quarter && now - m_lastDraw < std::chrono::seconds(10) && done != total) return;
        if (percent == m_lastPercent) return;
        fmt::print(stderr, "{}: {}% ({} elapsed, {} left)\n", m_label, percent, formatSeconds(elapsed),
                   formatSeconds(eta));
    }
    m_lastPercent = percent;
    m_lastDraw = now;
}

void ProgressDisplay::finish() {
    if (m_drawn) fmt::print(stderr, "\n");
    m_drawn = false;
}

FramesRemaining::FramesRemaining(std::size_t total, std::chrono::steady_clock::time_point start)
    : m_total(total), m_start(start) {}

void FramesRemaining::finished(bool rendered) {
    ++m_finished;
    m_rendered += rendered;
}

std::string FramesRemaining::text() const {
    const std::size_t left = m_total > m_finished ? m_total - m_finished : 0;
    if (left == 0) return "";
    if (m_rendered == 0) return fmt::format("; {} left", left);
    const double elapsed = secondsSince(m_start);
    return fmt::format("; {} left, about {}", left, formatSeconds(elapsed / double(m_rendered) * double(left)));
}

}  // namespace versor::tools
