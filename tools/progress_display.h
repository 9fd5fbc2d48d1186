// Progress on stderr: a redrawn bar when stderr is a terminal, plain periodic lines otherwise
// (logs of batch jobs stay readable).
#pragma once

#include <chrono>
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

}  // namespace versor::tools
