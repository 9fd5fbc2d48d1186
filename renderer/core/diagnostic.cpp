#include "renderer/core/diagnostic.h"

#include <cstddef>
#include <string_view>

#include <fmt/format.h>

#include "renderer/core/caret_excerpt.h"

namespace versor {
namespace {

// The source line (or a window of it) and, under it, the caret at `column`, after a gutter with
// the line number as compilers print it.
std::string excerpt(std::string_view line, int lineNumber, int column) {
    const CaretExcerpt shown = caretExcerpt(line, column > 0 ? std::size_t(column) : 0);
    const std::string number = fmt::format("{:>5}", lineNumber);
    return fmt::format("\n{} | {}\n{} | {}^", number, shown.shown, std::string(number.size(), ' '), shown.pad);
}

}  // namespace

const char* severityName(Severity severity) { return severity == Severity::Error ? "error" : "warning"; }

std::string Diagnostic::format() const {
    std::string text;
    if (!file.empty()) text += file + ":";
    if (line > 0) {
        text += fmt::format("{}:", line);
        if (column > 0) text += fmt::format("{}:", column);
    }
    if (!text.empty()) text += ' ';
    text += fmt::format("{}: ", severityName(severity));
    if (!path.empty()) text += path + ": ";
    text += message;
    if (line > 0 && !sourceLine.empty()) text += excerpt(sourceLine, line, column);
    return text;
}

}  // namespace versor
