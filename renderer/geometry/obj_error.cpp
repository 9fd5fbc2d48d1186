#include "renderer/geometry/obj_error.h"

#include <cassert>

#include <fmt/format.h>

namespace versor {
namespace {

Diagnostic asError(Diagnostic diagnostic) {
    diagnostic.severity = Severity::Error;
    return diagnostic;
}

// "file", "file:line" or "file:line:column": what Diagnostic::format() puts before ": error:".
std::string location(const Diagnostic& d) {
    std::string text = d.file;
    if (d.line > 0) {
        text += fmt::format(":{}", d.line);
        if (d.column > 0) text += fmt::format(":{}", d.column);
    }
    return text;
}

}  // namespace

ObjError::ObjError(Diagnostic diagnostic)
    : ObjError(asError(diagnostic), location(diagnostic), asError(diagnostic).format()) {}

std::string ObjError::clause() const {
    std::string text = location(m_diagnostic) + ": " + m_diagnostic.message;
    if (m_diagnostic.line > 0 && !m_diagnostic.sourceLine.empty())
        text += fmt::format(" (the line is \"{}\")", m_diagnostic.sourceLine);
    return text;
}

// IoError builds "path: what"; splitting the formatted text after its location gives exactly the
// diagnostic's text.
ObjError::ObjError(Diagnostic diagnostic, const std::string& location, const std::string& text)
    : IoError(location, text.substr(location.size() + 2)), m_diagnostic(std::move(diagnostic)) {
    assert(text.compare(0, location.size() + 2, location + ": ") == 0);
}

}  // namespace versor
