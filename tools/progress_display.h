// Progress on stderr: a redrawn bar when stderr is a terminal, plain periodic lines otherwise
// (logs of batch jobs stay readable).
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace versor::tools {

class ProgressDisplay {
public:
    /// `label` prefixes every report, e.g. "frame 12".
    explicit ProgressDisplay(std::string label, bool enabled = true);

    /// Reports `done` of `total` units. Cheap when nothing needs drawing.
    void update(int done, int total);

    /// Ends the bar's line (a terminal) so later output starts on a fresh line.
    void finish();

private:
    std::string m_label;
    bool m_enabled;
    bool m_terminal;
    bool m_drawn = false;
    std::chrono::steady_clock::time_point m_start;
    std::chrono::steady_clock::time_point m_lastDraw;
    int m_lastPercent = -1;
};

/// The time left of a run of many frames (render's sequence, a whole batch): the time so far per
/// frame rendered, times the frames left. A frame skipped (already complete, or left to another
/// worker) costs next to nothing, so it counts in neither. Frames, not samples: a batch knows a
/// scene's resolution and samples only once it loads it, and scenes load one at a time.
class FramesRemaining {
public:
    /// `total` frames, timed from `start` (the command's start: loading and building count).
    FramesRemaining(std::size_t total, std::chrono::steady_clock::time_point start);

    /// One more frame finished: rendered, or skipped.
    void finished(bool rendered);

    /// "; 7 left, about 12.3 s" (nothing rendered yet: "; 7 left"), or "" when none is left.
    std::string text() const;

private:
    std::size_t m_total;
    std::chrono::steady_clock::time_point m_start;
    std::size_t m_finished = 0;
    std::size_t m_rendered = 0;
};

}  // namespace versor::tools
