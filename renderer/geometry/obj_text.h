// Reading OBJ and MTL text line by line, for the checks tinyobjloader does not make: it reads
// "v 1 abc 3" as (1, 0, 3) and "Kd 0.5" as (0.5, 0, 0) without a word, and reports an index out
// of range only as a warning at the last line. These helpers split lines exactly as tinyobjloader
// does (so line numbers agree), into tokens that know their column, and parse numbers strictly.
#pragma once

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "renderer/core/diagnostic.h"

namespace versor {

/// One whitespace-separated word of a line and its 1-based column in characters.
struct ObjToken {
    std::string_view text;
    int column = 0;
};

/// One line of an OBJ or MTL file, split into tokens. A token starting with '#' begins a comment:
/// it and the rest of the line are not tokens (commentStart is its byte offset, or npos).
struct ObjLine {
    int number = 0;
    std::string_view text;
    std::vector<ObjToken> tokens;
    std::size_t commentStart = std::string_view::npos;

    /// The text after the keyword, trimmed, comment excluded (e.g. a material name with spaces).
    std::string_view rest() const;
};

/// Calls f(const ObjLine&) for every line of `text`. Lines end at "\n", "\r\n" or a lone "\r",
/// as tinyobjloader's safeGetline has it.
template <typename F>
void forEachObjLine(std::string_view text, F&& f);

/// Splits a line into tokens (spaces and tabs separate them), reusing `line`'s storage.
void splitObjLine(std::string_view text, int number, ObjLine& line);

/// The number a token spells, or nullopt unless the whole token is a finite decimal or
/// scientific number (a leading '+' is allowed).
std::optional<double> parseObjNumber(std::string_view token);

/// The integer a token spells, or nullopt unless the whole token is one that fits 32 bits.
std::optional<std::int32_t> parseObjInteger(std::string_view token);

/// The whole file at `path`; `file` names it in the ObjError thrown if it cannot be read.
std::string readObjText(const std::filesystem::path& path, const std::string& file);

/// A diagnostic about `line` of `file`, pointing at column `column` (0: the whole line).
Diagnostic objDiagnostic(const std::string& file, const ObjLine& line, int column, std::string message);

// ---- implementation ------------------------------------------------------------------------

template <typename F>
void forEachObjLine(std::string_view text, F&& f) {
    int number = 0;
    std::size_t start = 0;
    ObjLine line;  // one token buffer for all lines
    while (start < text.size()) {
        const std::size_t end = std::min(text.find_first_of("\r\n", start), text.size());
        splitObjLine(text.substr(start, end - start), ++number, line);
        f(std::as_const(line));
        const bool crlf = end + 1 < text.size() && text[end] == '\r' && text[end + 1] == '\n';
        start = end + (crlf ? 2 : 1);
    }
}

}  // namespace versor
