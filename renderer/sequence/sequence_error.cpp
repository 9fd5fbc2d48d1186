#include "renderer/sequence/sequence_error.h"

#include <algorithm>
#include <utility>

#include <fmt/format.h>

#include "renderer/core/caret_excerpt.h"

namespace versor {

namespace {

bool isControl(char c) {
    const auto u = static_cast<unsigned char>(c);
    return u < 0x20 || u == 0x7F;
}

// The text (or a window of it) on one line and a caret under `column` on the next, indented
// under the message. Empty when the text holds control characters: a newline would break the
// excerpt and an escaped one would move the caret (the column is in the message anyway).
std::string excerpt(std::string_view text, std::size_t column) {
    if (column == 0 || text.empty() || std::any_of(text.begin(), text.end(), isControl)) return {};
    const CaretExcerpt shown = caretExcerpt(text, column);
    return fmt::format("\n    {}\n    {}^", shown.shown, shown.pad);
}

}  // namespace

SequenceError::SequenceError(std::string origin, std::string text, std::size_t column, std::string reason)
    : Error(text.empty() && column == 0
                ? fmt::format("{}: {}", origin, reason)
                : fmt::format("{} {}: {}{}", origin, quoted(text), reason, excerpt(text, column))),
      m_origin(std::move(origin)), m_text(std::move(text)), m_column(column), m_reason(std::move(reason)) {}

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
    return 1 +
           std::size_t(std::count_if(before.begin(), before.end(), [](char c) { return !isUtf8ContinuationByte(c); }));
}

}  // namespace versor
