#include "renderer/core/fingerprint.h"

#include <fmt/format.h>

namespace versor {

std::string fingerprint(std::string_view text) { return fmt::format("{:016x}", fnv1a64(text)); }

}  // namespace versor
