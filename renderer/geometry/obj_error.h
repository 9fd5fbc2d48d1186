// The error for an OBJ or MTL file that cannot be read: missing, unreadable or malformed. It keeps
// the place as parts, like the scene's errors, and prints in the same compiler style.
#pragma once

#include "renderer/core/diagnostic.h"
#include "renderer/core/error.h"

namespace versor {

/// A user error in an OBJ or MTL file. what() is diagnostic().format(), which starts with the
/// path (as IoError promises), e.g.
///     meshes/chair.obj:12:7: error: face index 40 is out of range: the file has 38 positions
///        12 | f 1 2 40
///           |       ^
class ObjError : public IoError {
public:
    /// `diagnostic.severity` is forced to Severity::Error; `diagnostic.file` must not be empty.
    explicit ObjError(Diagnostic diagnostic);

    /// All parts of the error.
    const Diagnostic& diagnostic() const { return m_diagnostic; }
    /// The error as a clause inside another error's message (the scene's that names the mesh),
    /// without a second "error:" and excerpt: "meshes/chair.obj:12:7: face index 40 is out of
    /// range: ... (the line is "f 1 2 40")".
    std::string clause() const;

private:
    ObjError(Diagnostic diagnostic, const std::string& location, const std::string& text);

    Diagnostic m_diagnostic;
};

}  // namespace versor
