#include "renderer/core/diagnostic.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstddef>
#include <string_view>
#include <vector>

namespace versor {
namespace {

// Lines longer than this many characters are shown as a window around the caret, so a minified
// one-line scene does not flood the terminal.
constexpr std::size_t kMaxExcerptCharacters = 100;
constexpr std::size_t kContextBeforeCaret = 40;

bool isContinuationByte(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

// Byte offsets at which each UTF-8 character of `text` starts, plus text.size() at the end.
std::vector<std::size_t> characterStarts(std::string_view text) {
    std::vector<std::size_t> starts;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (!isContinuationByte(text[i])) starts.push_back(i);
    }
    starts.push_back(text.size());
    return starts;
}

// The source line (or a window of it) and, under it, blanks up to the caret. Tabs before the
// caret are copied as tabs so the caret lines up whatever the terminal's tab width.
std::string excerpt(std::string_view line, int lineNumber, int column) {
    const std::vector<std::size_t> starts = characterStarts(line);
    const std::size_t characters = starts.size() - 1;
    // The caret may sit one past the last character (an error at the end of a line or file).
    const std::size_t caret = std::min<std::size_t>(column > 0 ? std::size_t(column) - 1 : 0, characters);

    std::size_t first = 0;
    std::size_t last = characters;
    if (characters > kMaxExcerptCharacters) {
        first = caret > kContextBeforeCaret ? caret - kContextBeforeCaret : 0;
        last = std::min(characters, first + kMaxExcerptCharacters);
    }
    const std::string_view lead = first > 0 ? "..." : "";
    const std::string_view tail = last < characters ? "..." : "";

    std::string pad(lead.size(), ' ');
    for (std::size_t i = first; i < caret; ++i) pad += line[starts[i]] == '\t' ? '\t' : ' ';

    const std::string number = fmt::format("{:>5}", lineNumber);
    const std::string_view shown = line.substr(starts[first], starts[last] - starts[first]);
    return fmt::format("\n{} | {}{}{}\n{} | {}^", number, lead, shown, tail, std::string(number.size(), ' '), pad);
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
