#include "renderer/scene/json_syntax_error.h"

#include "renderer/scene/json_text.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>

namespace versor {
namespace {

using namespace json_text;

constexpr std::size_t kMaxQuotedBytes = 40;

bool startsWith(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }

std::string lowerAscii(std::string_view s) {
    std::string lower(s);
    for (char& c : lower) {
        if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
    }
    return lower;
}

// At most kMaxQuotedBytes of `s`, cut at a UTF-8 character boundary, with "..." if shortened.
std::string shortened(std::string_view s) {
    if (s.size() <= kMaxQuotedBytes) return std::string(s);
    std::size_t cut = kMaxQuotedBytes - 3;
    while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;
    return std::string(s.substr(0, cut)) + "...";
}

// The bytes of the UTF-8 character starting at `at` (one byte if it is not a valid lead byte).
std::string_view characterAt(std::string_view text, std::size_t at) {
    std::size_t end = at + 1;
    while (end < text.size() && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80 && end - at < 4) ++end;
    return text.substr(at, end - at);
}

// The last non-whitespace byte before `offset`, or npos.
std::size_t previousSignificant(std::string_view text, std::size_t offset) {
    const std::size_t start = runStartBefore(text, offset, isWhitespace);
    return start == 0 ? std::string_view::npos : start - 1;
}

// nlohmann's message is "[json.exception...] parse error at line L, column C: syntax error while
// parsing <context> - <detail>"; the context says what the parser was reading.
struct NlohmannMessage {
    std::string_view context;  // "value", "object key", "object separator", "object", "array"
    std::string_view detail;   // "unexpected ']'; expected ...", "invalid literal; last read: ..."
};

NlohmannMessage splitMessage(std::string_view what) {
    NlohmannMessage parts;
    const std::size_t syntax = what.find("syntax error ");
    if (syntax == std::string_view::npos) {
        const std::size_t colon = what.find(": ");
        parts.detail = colon == std::string_view::npos ? what : what.substr(colon + 2);
        return parts;
    }
    std::string_view rest = what.substr(syntax + 13);
    if (startsWith(rest, "while parsing ")) {
        rest.remove_prefix(14);
        const std::size_t dash = rest.find(" - ");
        parts.context = rest.substr(0, dash);
        rest = dash == std::string_view::npos ? std::string_view() : rest.substr(dash + 3);
    } else if (startsWith(rest, "- ")) {
        rest.remove_prefix(2);
    }
    parts.detail = rest;
    return parts;
}

// Words for the token starting at `at`: "'}'", "a string \"abc\"", "the number 12", "true".
std::string describeToken(std::string_view text, std::size_t at) {
    if (at >= text.size()) return "the end of the file";
    const char c = text[at];
    if (c == '"') {
        const std::size_t close = std::min(closingQuoteAfter(text, at) + 1, text.size());
        return "a string " + shortened(text.substr(at, close - at));
    }
    if (c == '-' || (c >= '0' && c <= '9')) {
        return "the number " + shortened(text.substr(at, runEndFrom(text, at, isNumberChar) - at));
    }
    if (isWordChar(c)) return shortened(text.substr(at, runEndFrom(text, at, isWordChar) - at));
    return fmt::format("'{}'", characterAt(text, at));
}

// The first byte of the complete token whose last byte is at `last` (the parser has just read
// it and found it out of place).
std::size_t tokenStartEndingAt(std::string_view text, std::size_t last) {
    const char c = text[last];
    if (c == '"') return openingQuoteBefore(text, last);
    if (isNumberChar(c) || isWordChar(c)) return runStartBefore(text, last + 1, isWordChar);
    return last;
}

SyntaxErrorReport afterTheEnd(std::size_t start, std::string_view found) {
    return {start, fmt::format("extra content after the end of the JSON value: found {} (a file holds a single "
                               "value; wrap several in an array or an object)",
                               found)};
}

// " (the array opened at line 3, column 7 is still open)" when `closer` closes the wrong kind of
// container, else "".
std::string stillOpen(const SyntaxErrorContext& context, char closer) {
    if (context.open.empty() || (closer != '}' && closer != ']')) return {};
    const SyntaxErrorContext::OpenContainer& innermost = context.open.back();
    if (innermost.isObject == (closer == '}')) return {};
    const SourcePosition opened = context.positionOf(innermost.offset);
    return fmt::format(" (the {} opened at line {}, column {} is still open)", innermost.isObject ? "object" : "array",
                       opened.line, opened.column);
}

SyntaxErrorReport explainEndOfInput(const SyntaxErrorContext& context) {
    const std::string_view text = context.text;
    const std::size_t end = runStartBefore(text, text.size(), isWhitespace);
    // Only whitespace, or only a byte order mark: nothing was written.
    if (end == 0 || (end == 3 && startsWith(text, "\xEF\xBB\xBF"))) {
        return {0, "the file is empty; expected a JSON value (a scene is an object { ... })"};
    }
    if (context.open.empty()) return {end, "unexpected end of the file; expected a JSON value"};
    const SyntaxErrorContext::OpenContainer& innermost = context.open.back();
    const SourcePosition opened = context.positionOf(innermost.offset);
    return {end, fmt::format("unexpected end of the file: the {} opened at line {}, column {} is not closed "
                             "(is the file truncated?)",
                             innermost.isObject ? "object" : "array", opened.line, opened.column)};
}

SyntaxErrorReport explainBadWord(const SyntaxErrorContext& context, NlohmannMessage message, std::size_t last) {
    const std::string_view text = context.text;
    // The lexer stops on the first byte that cannot continue a literal; the word may start before.
    std::size_t start = last;
    if (start < text.size() && !isWordChar(text[start]) && start > 0 && isWordChar(text[start - 1])) --start;
    if (start < text.size() && isWordChar(text[start])) start = runStartBefore(text, start, isWordChar);
    if (start >= text.size()) return {start, "unexpected end of the file; expected a JSON value"};

    const char c = text[start];
    if (c == '/' && start + 1 < text.size() && (text[start + 1] == '/' || text[start + 1] == '*')) {
        return {start, "comments are not allowed in JSON"};
    }
    if (c == '\'') return {start, "strings must be in double quotes (\"...\"), not single quotes"};
    if (!isWordChar(c)) return {start, fmt::format("unexpected character '{}'", characterAt(text, start))};

    const std::string word = shortened(text.substr(start, runEndFrom(text, start, isWordChar) - start));
    if (context.rootComplete) return afterTheEnd(start, fmt::format("'{}'", word));
    if (c == '.' && word.size() > 1 && word[1] >= '0' && word[1] <= '9') {
        return {start, fmt::format("a number needs a digit before its decimal point: write 0{}", word)};
    }
    if (message.context == "object key") {
        return {start, fmt::format("object keys must be strings in double quotes: write \"{}\"", word)};
    }
    const std::string lower = lowerAscii(word);
    for (const std::string_view literal : {"true", "false", "null"}) {
        if (lower == literal)
            return {start, fmt::format("unknown word '{}'; JSON writes it in lower case: {}", word, literal)};
    }
    const std::string_view magnitude = std::string_view(lower).substr(lower[0] == '-' || lower[0] == '+' ? 1 : 0);
    if (magnitude == "nan" || magnitude == "inf" || magnitude == "infinity") {
        return {start, fmt::format("'{}' is not a JSON number: JSON has no NaN or infinity", word)};
    }
    return {start,
            fmt::format("expected a value (an object, array, string, number, true, false or null), found '{}'", word)};
}

SyntaxErrorReport explainString(const SyntaxErrorContext& context, std::string_view problem, std::size_t last) {
    const std::string_view text = context.text;
    const std::size_t open = openingQuoteBefore(text, std::min(last, text.size()));
    if (startsWith(problem, "missing closing quote")) {
        return {open, "unterminated string: the file ends before its closing quote"};
    }
    if (startsWith(problem, "control character U+000A") || startsWith(problem, "control character U+000D")) {
        return {open,
                "unterminated string: no closing quote before the end of the line "
                "(to put a line break inside a string, write \\n)"};
    }
    if (startsWith(problem, "forbidden character after backslash")) {
        return {last - 1, fmt::format("invalid escape sequence '\\{}' in a string; JSON allows \\\" \\\\ \\/ \\b "
                                      "\\f \\n \\r \\t and \\uXXXX",
                                      characterAt(text, last))};
    }
    if (startsWith(problem, "ill-formed UTF-8 byte")) {
        return {last, "invalid UTF-8 in a string (scene files must be saved as UTF-8, not e.g. Latin-1)"};
    }
    if (startsWith(problem, "control character")) {
        // "control character U+0009 (HT) must be escaped to \u0009 or \t"
        const std::size_t cut = std::min(problem.find(" must be escaped"), problem.size());
        return {last, fmt::format("raw {} in a string; it{}", problem.substr(0, cut), problem.substr(cut))};
    }
    return {last, fmt::format("invalid string: {}", problem)};
}

SyntaxErrorReport explainLexical(const SyntaxErrorContext& context, NlohmannMessage message, std::size_t last) {
    std::string_view problem = message.detail.substr(0, message.detail.find("; last read: '"));
    if (startsWith(problem, "invalid string: ")) return explainString(context, problem.substr(16), last);
    if (startsWith(problem, "invalid number; ")) {
        const std::string_view text = context.text;
        const std::size_t start = runStartBefore(text, std::min(last, text.size()), isNumberChar);
        if (startsWith(text.substr(start), "-") && last < text.size() && isWordChar(text[last])) {
            return explainBadWord(context, message, last);  // "-Infinity", "-NaN"
        }
        return {last, fmt::format("invalid number '{}': {}", shortened(text.substr(start, last - start)),
                                  problem.substr(16))};
    }
    if (startsWith(problem, "invalid literal")) return explainBadWord(context, message, last);
    if (startsWith(problem, "invalid BOM")) return {0, "invalid byte order mark at the start of the file"};
    return {last, std::string(problem)};
}

SyntaxErrorReport explainUnexpected(const SyntaxErrorContext& context, NlohmannMessage message, std::size_t last) {
    const std::string_view text = context.text;
    const std::size_t start = tokenStartEndingAt(text, last);
    const std::string found = describeToken(text, start);
    const std::size_t previous = previousSignificant(text, start);
    const bool afterComma = previous != std::string_view::npos && text[previous] == ',';

    if ((text[start] == '}' || text[start] == ']') && afterComma) {
        return {previous,
                fmt::format("trailing comma: JSON allows no ',' after the last {} of an {}",
                            text[start] == '}' ? "member" : "element", text[start] == '}' ? "object" : "array")};
    }
    // The lexer ends "01" after the "0", so the parser meets a second number.
    const std::size_t digits = text[start] == '-' ? start + 1 : start;
    if (digits + 1 < text.size() && text[digits] == '0' && text[digits + 1] >= '0' && text[digits + 1] <= '9') {
        const std::size_t end = runEndFrom(text, start, isNumberChar);
        return {start,
                fmt::format("numbers must not have leading zeros: {}", shortened(text.substr(start, end - start)))};
    }
    if (message.context == "object key") return {start, "expected a key in double quotes, found " + found};
    if (message.context == "object separator") return {start, "expected ':' after the key, found " + found};
    if (message.context == "object") {
        const std::string hint =
            text[start] == '"' ? " (is a ',' missing before it?)" : stillOpen(context, text[start]);
        return {start, fmt::format("expected ',' or '}}' after the member, found {}{}", found, hint)};
    }
    if (message.context == "array") {
        const bool closer = text[start] == '}' || text[start] == ']';
        const std::string hint = closer ? stillOpen(context, text[start]) : " (is a ',' missing before it?)";
        return {start, fmt::format("expected ',' or ']' after the element, found {}{}", found, hint)};
    }
    if (context.rootComplete) return afterTheEnd(start, found);
    return {start, "expected a value, found " + found};
}

}  // namespace

SyntaxErrorReport explainSyntaxError(const SyntaxErrorContext& context) {
    const std::string_view text = context.text;
    // The last byte the lexer read; text.size() once it has read the end of the input.
    const std::size_t last = std::min(context.position, text.size() + 1) - (context.position > 0 ? 1 : 0);

    if (context.id == 406) {  // a number that overflows a double, e.g. 1e400
        const std::size_t start = runStartBefore(text, std::min(context.position, text.size()), isNumberChar);
        const std::size_t end = runEndFrom(text, start, isNumberChar);
        return {start, fmt::format("the number {} is too large: numbers must lie within about ±1.8e308",
                                   shortened(text.substr(start, end - start)))};
    }
    const NlohmannMessage message = splitMessage(context.what);
    if (startsWith(message.detail, "unexpected end of input")) return explainEndOfInput(context);
    if (startsWith(message.detail, "invalid ")) {
        if (last >= text.size() && !startsWith(message.detail, "invalid string")) return explainEndOfInput(context);
        return explainLexical(context, message, last);
    }
    if (startsWith(message.detail, "unexpected ") && last < text.size()) {
        return explainUnexpected(context, message, last);
    }
    return {std::min(last, text.size()), std::string(message.detail)};
}

}  // namespace versor
