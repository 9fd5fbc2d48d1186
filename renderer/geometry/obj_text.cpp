#include "renderer/geometry/obj_text.h"

#include <charconv>
#include <cmath>
#include <limits>

#include "renderer/core/input_file.h"
#include "renderer/geometry/obj_error.h"

namespace versor {
namespace {

bool isBlank(char c) { return c == ' ' || c == '\t'; }

bool isContinuation(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

std::string_view trim(std::string_view s) {
    while (!s.empty() && isBlank(s.front())) s.remove_prefix(1);
    while (!s.empty() && isBlank(s.back())) s.remove_suffix(1);
    return s;
}

}  // namespace

std::string_view ObjLine::rest() const {
    if (tokens.empty()) return {};
    const std::size_t keywordEnd =
        static_cast<std::size_t>(tokens[0].text.data() - text.data()) + tokens[0].text.size();
    const std::size_t end = std::min(commentStart, text.size());
    return keywordEnd >= end ? std::string_view{} : trim(text.substr(keywordEnd, end - keywordEnd));
}

void splitObjLine(std::string_view text, int number, ObjLine& line) {
    line.number = number;
    line.text = text;
    line.tokens.clear();
    line.commentStart = std::string_view::npos;
    // Columns count characters, so skip UTF-8 continuation bytes while counting.
    int column = 1;
    const auto advance = [&](std::size_t& i) {
        if (!isContinuation(text[i])) ++column;
        ++i;
    };
    std::size_t i = 0;
    while (i < text.size()) {
        while (i < text.size() && isBlank(text[i])) advance(i);
        if (i == text.size()) break;
        if (text[i] == '#') {
            line.commentStart = i;
            break;
        }
        const std::size_t begin = i;
        const int beginColumn = column;
        while (i < text.size() && !isBlank(text[i])) advance(i);
        line.tokens.push_back({text.substr(begin, i - begin), beginColumn});
    }
}

std::optional<double> parseObjNumber(std::string_view token) {
    if (!token.empty() && token.front() == '+') token.remove_prefix(1);
    double value = 0;
    const char* end = token.data() + token.size();
    const auto [ptr, ec] = std::from_chars(token.data(), end, value);
    if (ec != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
    return value;
}

std::optional<std::int32_t> parseObjInteger(std::string_view token) {
    if (!token.empty() && token.front() == '+') token.remove_prefix(1);
    std::int32_t value = 0;
    const char* end = token.data() + token.size();
    const auto [ptr, ec] = std::from_chars(token.data(), end, value);
    if (ec != std::errc() || ptr != end) return std::nullopt;
    return value;
}

std::string readObjText(const std::filesystem::path& path, const std::string& file) {
    try {
        return readInputFile(path.string(), kMaxMeshInputBytes);
    } catch (const InputFileError& e) {
        throw ObjError(Diagnostic{Severity::Error, file, 0, 0, "", "cannot open: " + e.reason(), ""});
    }
}

Diagnostic objDiagnostic(const std::string& file, const ObjLine& line, int column, std::string message) {
    Diagnostic d;
    d.file = file;
    d.line = line.number;
    d.column = column;
    d.message = std::move(message);
    d.sourceLine = std::string(line.text);
    return d;
}

}  // namespace versor
