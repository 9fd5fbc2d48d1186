#include "renderer/geometry/obj_text.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include <fmt/format.h>

#include "renderer/geometry/obj_error.h"

namespace versor {
namespace {

bool isBlank(char c) { return c == ' ' || c == '\t'; }

// Characters (UTF-8 code points) in text[0, offset), plus one: a 1-based column.
int columnOf(std::string_view text, std::size_t offset) {
    int column = 1;
    for (std::size_t i = 0; i < offset; ++i)
        if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) ++column;
    return column;
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && isBlank(s.front())) s.remove_prefix(1);
    while (!s.empty() && isBlank(s.back())) s.remove_suffix(1);
    return s;
}

}  // namespace

std::string_view ObjLine::rest() const {
    if (tokens.empty()) return {};
    const std::size_t keywordEnd = static_cast<std::size_t>(tokens[0].text.data() - text.data()) + tokens[0].text.size();
    const std::size_t end = std::min(commentStart, text.size());
    return keywordEnd >= end ? std::string_view{} : trim(text.substr(keywordEnd, end - keywordEnd));
}

ObjLine splitObjLine(std::string_view text, int number) {
    ObjLine line;
    line.number = number;
    line.text = text;
    std::size_t i = 0;
    while (i < text.size()) {
        while (i < text.size() && isBlank(text[i])) ++i;
        if (i == text.size()) break;
        if (text[i] == '#') {
            line.commentStart = i;
            break;
        }
        std::size_t end = i;
        while (end < text.size() && !isBlank(text[end])) ++end;
        line.tokens.push_back({text.substr(i, end - i), columnOf(text, i)});
        i = end;
    }
    return line;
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
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw ObjError(Diagnostic{Severity::Error, file, 0, 0, "", "cannot open: is a directory", ""});
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        const int error = errno;
        throw ObjError(Diagnostic{Severity::Error, file, 0, 0, "", fmt::format("cannot open: {}", std::strerror(error)), ""});
    }
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw ObjError(Diagnostic{Severity::Error, file, 0, 0, "", "read error", ""});
    return std::move(text).str();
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
