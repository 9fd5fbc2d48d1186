// A diagnostic is one error or warning about a user's input, kept as its parts (file, line,
// column, path inside the file, message, the offending source line) so that tools can print it
// for people or emit it as data. Errors (SceneError) and warnings (warnings.h) share this one
// format, modelled on compilers:
//
//     scenes/shot.json:12:20: error: /objects/2/orientation: expected ..., found an array of 3
//        12 |     "orientation": [0, 0, 1],
//           |                    ^
#pragma once

#include <string>

namespace versor {

/// How bad a diagnostic is; decides the word after the location ("error:" or "warning:").
enum class Severity { Error, Warning };

/// One message about a place in a user's file. Every part may be missing: an empty file, a line or
/// column of 0, an empty path or an empty source line are simply left out when formatting.
struct Diagnostic {
    Severity severity = Severity::Error;
    /// The file exactly as the user named it (not made absolute), or empty.
    std::string file;
    /// 1-based line number, 0 when unknown.
    int line = 0;
    /// 1-based column counted in Unicode characters (UTF-8 code points, not bytes; a tab is one
    /// character), 0 when unknown.
    int column = 0;
    /// Where in the document's structure, e.g. a JSON pointer "/objects/2/orientation"; may be
    /// empty (the whole document, or a syntax error).
    std::string path;
    /// What went wrong, in plain words, without location or trailing newline.
    std::string message;
    /// The full text of `line` without its line break, shown under the message with a caret at
    /// `column`; empty to show no excerpt.
    std::string sourceLine;

    /// The printable text: "file:line:col: error: path: message", then, when a source line is
    /// known, the line and a caret under the column. No trailing newline.
    std::string format() const;
};

/// "error" or "warning".
const char* severityName(Severity severity);

}  // namespace versor
