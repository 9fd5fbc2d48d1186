#include "renderer/core/warnings.h"

#include <atomic>
#include <utility>

namespace versor {
namespace {

WarningSink& stderrSink() {
    static StreamWarningSink sink(stderr);
    return sink;
}

// Null means "the stderr sink"; a plain pointer swap is all ScopedWarningSink needs.
std::atomic<WarningSink*> g_installedSink{nullptr};

}  // namespace

void WarningSink::report(const Diagnostic& warning) {
    std::string text = warning.format();
    const std::lock_guard lock(m_mutex);
    if (!m_seen.insert(text).second) {
        ++m_droppedRepeats;
        return;
    }
    deliver(warning, text);
}

std::size_t WarningSink::droppedRepeats() const {
    const std::lock_guard lock(m_mutex);
    return m_droppedRepeats;
}

void StreamWarningSink::deliver(const Diagnostic&, const std::string& text) {
    const std::string line = text + '\n';
    std::fwrite(line.data(), 1, line.size(), m_stream);
    std::fflush(m_stream);
}

void CollectingWarningSink::deliver(const Diagnostic& warning, const std::string& text) {
    const std::lock_guard lock(m_mutex);
    m_warnings.push_back(warning);
    m_texts.push_back(text);
}

std::vector<Diagnostic> CollectingWarningSink::warnings() const {
    const std::lock_guard lock(m_mutex);
    return m_warnings;
}

std::vector<std::string> CollectingWarningSink::texts() const {
    const std::lock_guard lock(m_mutex);
    return m_texts;
}

WarningSink& currentWarningSink() {
    WarningSink* installed = g_installedSink.load();
    return installed != nullptr ? *installed : stderrSink();
}

ScopedWarningSink::ScopedWarningSink(WarningSink& sink) : m_previous(g_installedSink.exchange(&sink)) {}

ScopedWarningSink::~ScopedWarningSink() { g_installedSink.store(m_previous); }

void warn(Diagnostic warning) {
    warning.severity = Severity::Warning;
    currentWarningSink().report(warning);
}

void warn(std::string message) {
    Diagnostic warning;
    warning.message = std::move(message);
    warn(std::move(warning));
}

}  // namespace versor
