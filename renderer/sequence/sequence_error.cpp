#include "renderer/sequence/sequence_error.h"

#include <algorithm>
#include <utility>
#include <vector>

#include <fmt/format.h>

namespace versor {

namespace {

// A text longer than this is shown as a window around the caret, so a generated list of
// thousands of frames does not wrap the caret line out of place.
constexpr std::size_t kMaxExcerptCharacters = 100;
constexpr std::size_t kContextBeforeCaret = 40;

bool isContinuationByte(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

bool isControl(char c) {
    const auto u = static_cast<unsigned char>(c);
    return u < 0x20 || u == 0x7F;
}

// Byte offsets at which each character of `text` starts, plus text.size() at the end.
std::vector<std::size_t> characterStarts(std::string_view text) {
    std::vector<std::size_t> starts;
    for (std::size_t i = 0; i < text.size(); ++i)
        if (!isContinuationByte(text[i])) starts.push_back(i);
    starts.push_back(text.size());
    return starts;
}

// The text (or a window of it) on one line and a caret under `column` on the next, indented
// under the message. Empty when the text holds control characters: a newline would break the
// excerpt and an escaped one would move the caret (the column is in the message anyway).
std::string excerpt(std::string_view text, std::size_t column) {
    if (column == 0 || text.empty() || std::any_of(text.begin(), text.end(), isControl)) return {};
    const std::vector<std::size_t> starts = characterStarts(text);
    const std::size_t characters = starts.size() - 1;
    const std::size_t caret = std::min(column - 1, characters);  // may sit one past the end

    std::size_t first = 0;
    std::size_t last = characters;
    if (characters > kMaxExcerptCharacters) {
        first = caret > kContextBeforeCaret ? caret - kContextBeforeCaret : 0;
        last = std::min(characters, first + kMaxExcerptCharacters);
    }
    const std::string_view lead = first > 0 ? "..." : "";
    const std::string_view tail = last < characters ? "..." : "";
    const std::string_view shown = text.substr(starts[first], starts[last] - starts[first]);
    const std::string pad(lead.size() + caret - first, ' ');
    return fmt::format("\n    {}{}{}\n    {}^", lead, shown, tail, pad);
}

}  // namespace

SequenceError::SequenceError(std::string origin, std::string text, std::size_t column, std::string reason)
    : Error(text.empty() && column == 0 ? fmt::format("{}: {}", origin, reason)
                                         : fmt::format("{} {}: {}{}", origin, quoted(text), reason, excerpt(text, column))),
      m_origin(std::move(origin)),
      m_text(std::move(text)),
      m_column(column),
      m_reason(std::move(reason)) {}

std::string quoted(std::string_view text) {
    std::string out = "\"";
    for (const char c : text) {
        switch (c) {
            case '"': out += "\\\""; break;
            case '\\': out += "\\\\"; break;
            case '\n': out += "\\n"; break;
            case '\t': out += "\\t"; break;
            case '\r': out += "\\r"; break;
            default:
                if (isControl(c))
                    out += fmt::format("\\x{:02X}", static_cast<unsigned char>(c));
                else
                    out += c;
        }
    }
    return out + "\"";
}

std::size_t columnAt(std::string_view text, std::size_t offset) {
    const std::string_view before = text.substr(0, std::min(offset, text.size()));
    return 1 + std::size_t(std::count_if(before.begin(), before.end(), [](char c) { return !isContinuationByte(c); }));
}

}  // namespace versor
