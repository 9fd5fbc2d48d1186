// Turns nlohmann's JSON syntax errors ("[json.exception.parse_error.101] parse error at line 3,
// column 9: syntax error while parsing object key - unexpected '}'; expected string literal")
// into a precise place and plain words ("trailing comma: JSON allows no ',' after the last
// member"), using the source text and what the document builder knew when parsing stopped.
// Internal to JsonDocument.
#pragma once

#include "renderer/scene/json_document.h"

#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <string_view>

namespace versor {

/// Everything known at the moment nlohmann reported a syntax error.
struct SyntaxErrorContext {
    /// An object or array that was open (not yet closed) when parsing stopped.
    struct OpenContainer {
        bool isObject = false;
        std::size_t offset = 0;  // of its '{' or '['
    };

    std::string_view text;
    /// nlohmann's position: the number of bytes the lexer had read, not counting a look-ahead it
    /// gave back; text.size() + 1 once it has read the end of the input.
    std::size_t position = 0;
    /// nlohmann's exception id (101 syntax error, 406 number overflow, ...) and what().
    int id = 0;
    std::string_view what;
    /// Outermost first.
    std::span<const OpenContainer> open;
    /// The top-level value was complete, so whatever follows is extra.
    bool rootComplete = false;
    /// Line and column of a byte offset, for messages that mention a second place.
    std::function<SourcePosition(std::size_t)> positionOf;
};

/// Where a syntax error is (a byte offset into the text) and what it is, in plain words.
struct SyntaxErrorReport {
    std::size_t offset = 0;
    std::string message;
};

/// Explains the syntax error described by `context`.
SyntaxErrorReport explainSyntaxError(const SyntaxErrorContext& context);

}  // namespace versor
