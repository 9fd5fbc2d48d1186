// Small scanners over raw JSON text, shared by the document builder (to find where a token
// starts once nlohmann has read it) and the syntax-error explainer. They assume the text before
// the given offset was accepted by the JSON lexer. Internal to the scene module.
#pragma once

#include <cstddef>
#include <cstdio>
#include <string>
#include <string_view>

namespace versor::json_text {

/// JSON's four whitespace characters.
constexpr bool isWhitespace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

/// Characters that can appear in a JSON number.
constexpr bool isNumberChar(char c) {
    return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E';
}

/// Characters of a bare word such as true, NaN or an unquoted key (any non-ASCII byte counts,
/// so a word never ends inside a UTF-8 character).
constexpr bool isWordChar(char c) {
    const auto u = static_cast<unsigned char>(c);
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
           c == '+' || c == '.' || u >= 0x80;
}

/// True if the byte at `index` is preceded by an odd number of backslashes, i.e. escaped.
constexpr bool isEscaped(std::string_view text, std::size_t index) {
    std::size_t backslashes = 0;
    while (backslashes < index && text[index - 1 - backslashes] == '\\') ++backslashes;
    return backslashes % 2 == 1;
}

/// The opening quote of the string that contains (or ends at) byte `before`: the nearest
/// unescaped '"' before it. Inside a JSON string every raw '"' is escaped, so the first
/// unescaped one found going back is the opening quote.
constexpr std::size_t openingQuoteBefore(std::string_view text, std::size_t before) {
    for (std::size_t i = before; i-- > 0;) {
        if (text[i] == '"' && !isEscaped(text, i)) return i;
    }
    return 0;
}

/// The closing quote of the string whose opening quote is at `open`, or text.size() if the
/// string is not closed.
constexpr std::size_t closingQuoteAfter(std::string_view text, std::size_t open) {
    for (std::size_t i = open + 1; i < text.size(); ++i) {
        if (text[i] == '\\') {
            ++i;
        } else if (text[i] == '"') {
            return i;
        }
    }
    return text.size();
}

/// The first byte of the run of bytes satisfying `inRun` that ends just before `end`.
template <typename Predicate>
constexpr std::size_t runStartBefore(std::string_view text, std::size_t end, Predicate inRun) {
    while (end > 0 && inRun(text[end - 1])) --end;
    return end;
}

/// The first byte after the run of bytes satisfying `inRun` that starts at `start`.
template <typename Predicate>
constexpr std::size_t runEndFrom(std::string_view text, std::size_t start, Predicate inRun) {
    while (start < text.size() && inRun(text[start])) ++start;
    return start;
}

/// `s` as a JSON string literal for a message: quotes, backslashes and control characters
/// escaped; longer than `maxBytes` it is cut at a character boundary and ends in "...".
inline std::string quoteString(std::string_view s, std::size_t maxBytes = 40) {
    bool cut = false;
    if (s.size() > maxBytes) {
        std::size_t end = maxBytes;
        while (end > 0 && (static_cast<unsigned char>(s[end]) & 0xC0) == 0x80) --end;
        s = s.substr(0, end);
        cut = true;
    }
    std::string out = "\"";
    for (const char c : s) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (c == '\n') {
            out += "\\n";
        } else if (c == '\t') {
            out += "\\t";
        } else if (static_cast<unsigned char>(c) < 0x20) {
            char escape[8];
            std::snprintf(escape, sizeof escape, "\\u%04X", static_cast<unsigned>(static_cast<unsigned char>(c)));
            out += escape;
        } else {
            out += c;
        }
    }
    out += cut ? "...\"" : "\"";
    return out;
}

}  // namespace versor::json_text
