#include "renderer/scene/scene_error.h"

#include <utility>

namespace versor {

Diagnostic SceneError::asError(Diagnostic diagnostic) {
    diagnostic.severity = Severity::Error;
    return diagnostic;
}

SceneError::SceneError(Diagnostic diagnostic)
    : Error(asError(diagnostic).format()), m_diagnostic(asError(std::move(diagnostic))) {}

}  // namespace versor
