#include "renderer/core/error.h"

namespace versor {

IoError::IoError(const std::string& path, const std::string& what)
    : Error(path + ": " + what), m_path(path), m_reason(what) {}

}  // namespace versor
