// The HTML report of a comparison run (`versor compare --html FILE`): one self-contained file,
// every image embedded as a base64 PNG data URI, pairs ordered most severe first (unreadable,
// mismatched, failed, warned, matched), a summary table at the top (one row per pair: its
// verdict, the sets compared and what decided it, linking to its section), and per pair the test, reference and
// difference thumbnails side by side (hovering over the test shows the reference in its place, a pure-CSS swap), the
// reasons for the verdict, and the metrics of every channel set. Every string that comes from the user or the files is
// HTML-escaped.
#pragma once

#include <string>
#include <string_view>

#include "renderer/compare/comparison.h"

namespace versor {

/// `text` with &, <, >, " and ' replaced by character references.
std::string escapeHtml(std::string_view text);

/// The whole HTML document.
std::string htmlReport(const CompareRun& run, const CompareOptions& options);

}  // namespace versor
