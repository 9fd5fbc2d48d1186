// The comparison report for people: a table of every pair's channel sets and metrics (for
// stdout), and one verdict line per pair naming the frame, the channel set and the metric that
// decided it (for stderr).
#pragma once

#include <string>
#include <vector>

#include "renderer/compare/comparison.h"

namespace versor {

/// The table, one row per pair and channel set (a pair that could not be compared gets one
/// row), with a header line and a closing count of pairs per status. Ends in a newline.
std::string textTable(const CompareRun& run);

/// One line per pair (no newline): "frame 7 (a.0007.exr): failure: rgb: fail: 12 pixels ...",
/// "a.exr: match", "frame 3 (a.0003.exr): mismatch: different sizes: ...".
std::vector<std::string> verdictLines(const CompareRun& run);

/// How a pair is named in messages: "frame 7 (a.0007.exr)" or "a.exr".
std::string pairName(const ComparePair& pair);

}  // namespace versor
