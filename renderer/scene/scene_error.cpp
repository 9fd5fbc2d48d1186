#include "renderer/scene/scene_error.h"

#include <utility>

namespace versor {
namespace {

std::string formatAsError(Diagnostic diagnostic) {
    diagnostic.severity = Severity::Error;
    return diagnostic.format();
}

}  // namespace

SceneError::SceneError(Diagnostic diagnostic) : Error(formatAsError(diagnostic)), m_diagnostic(std::move(diagnostic)) {
    m_diagnostic.severity = Severity::Error;
}

}  // namespace versor
