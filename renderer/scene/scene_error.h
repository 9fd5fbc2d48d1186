// The error for everything wrong with a scene file: bad syntax, a value of the wrong kind, an
// unknown key, a reference to something that does not exist. It carries the place as parts
// (file, line, column, JSON pointer) as well as the finished compiler-style message, so batch
// tools can print it, or emit it as data, and move on to the next scene.
#pragma once

#include "renderer/core/diagnostic.h"
#include "renderer/core/error.h"

#include <string>

namespace versor {

/// A user error in a scene file. what() is the whole message, e.g.
///     scenes/shot.json:12:20: error: /objects/2/orientation: expected a quaternion [x, y, z, w]
///     of 4 numbers, found an array of 3
///        12 |     "orientation": [0, 0, 1],
///           |                    ^
/// Build one through JsonDocument or JsonNode, which know the place.
class SceneError : public Error {
public:
    /// `diagnostic.severity` is forced to Severity::Error.
    explicit SceneError(Diagnostic diagnostic);

    /// All parts of the error.
    const Diagnostic& diagnostic() const { return m_diagnostic; }
    /// The file as the user named it.
    const std::string& file() const { return m_diagnostic.file; }
    /// 1-based line, 0 if unknown.
    int line() const { return m_diagnostic.line; }
    /// 1-based column in characters, 0 if unknown.
    int column() const { return m_diagnostic.column; }
    /// RFC 6901 JSON pointer to the value at fault ("" for the whole document or a syntax error).
    const std::string& pointer() const { return m_diagnostic.path; }
    /// The message alone, without location or excerpt.
    const std::string& message() const { return m_diagnostic.message; }

private:
    Diagnostic m_diagnostic;
};

}  // namespace versor
