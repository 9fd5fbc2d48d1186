// Where the library's warnings go. The library never prints on its own: every module reports
// warnings (a quaternion that was not unit length and got normalized, an ignored setting, ...) to
// the current WarningSink. The default sink writes to stderr; a tool may install its own (e.g. to
// emit JSON), tests install a CollectingWarningSink.
//
// As in pbrt's processError, each warning is formatted whole before it is written, written in one
// piece under a mutex (so concurrent warnings never interleave), and an exact repeat of a warning
// the sink has already received is dropped (so a per-pixel problem is reported once, not a
// million times).
#pragma once

#include "renderer/core/diagnostic.h"

#include <cstdio>
#include <mutex>
#include <string>
#include <unordered_set>
#include <vector>

namespace versor {

/// Receives warnings. Thread-safe: report() may be called from any thread.
class WarningSink {
public:
    virtual ~WarningSink() = default;
    WarningSink() = default;
    WarningSink(const WarningSink&) = delete;
    WarningSink& operator=(const WarningSink&) = delete;

    /// Formats `warning` (see Diagnostic::format) and, unless this sink already received exactly
    /// the same text, hands it to deliver() under this sink's mutex.
    void report(const Diagnostic& warning);

    /// How many warnings were dropped as exact repeats.
    std::size_t droppedRepeats() const;

protected:
    /// Consumes one new warning; `text` is warning.format(). Called with the sink's mutex held, so
    /// implementations need no locking of their own.
    virtual void deliver(const Diagnostic& warning, const std::string& text) = 0;

private:
    mutable std::mutex m_mutex;
    std::unordered_set<std::string> m_seen;
    std::size_t m_droppedRepeats = 0;
};

/// Writes each warning followed by a newline to a C stream (stderr by default) in a single
/// fwrite, then flushes, so lines from different threads or processes never mix mid-message.
class StreamWarningSink final : public WarningSink {
public:
    /// The stream must outlive the sink; the sink does not close it.
    explicit StreamWarningSink(std::FILE* stream = stderr) : m_stream(stream) {}

protected:
    void deliver(const Diagnostic& warning, const std::string& text) override;

private:
    std::FILE* m_stream;
};

/// Keeps every warning it receives, in order; for tests and for tools that report at the end.
class CollectingWarningSink final : public WarningSink {
public:
    /// A copy of the warnings received so far.
    std::vector<Diagnostic> warnings() const;
    /// The formatted text of the warnings received so far.
    std::vector<std::string> texts() const;

protected:
    void deliver(const Diagnostic& warning, const std::string& text) override;

private:
    mutable std::mutex m_mutex;  // deliver() runs under the base's mutex; readers use this one
    std::vector<Diagnostic> m_warnings;
    std::vector<std::string> m_texts;
};

/// The sink warnings currently go to: the one installed by the innermost live ScopedWarningSink,
/// else a process-wide StreamWarningSink on stderr.
WarningSink& currentWarningSink();

/// Installs a sink for its lifetime and restores the previous one when destroyed. Installation
/// is process-wide (not per thread): install before starting work that warns, remove after it
/// has finished. The sink must outlive this object.
class ScopedWarningSink {
public:
    explicit ScopedWarningSink(WarningSink& sink);
    ~ScopedWarningSink();
    ScopedWarningSink(const ScopedWarningSink&) = delete;
    ScopedWarningSink& operator=(const ScopedWarningSink&) = delete;

private:
    WarningSink* m_previous;
};

/// Reports `warning` to the current sink, with its severity forced to Severity::Warning.
void warn(Diagnostic warning);

/// Reports a warning that has no place in a file, e.g. from the renderer: "warning: <message>".
void warn(std::string message);

}  // namespace versor
