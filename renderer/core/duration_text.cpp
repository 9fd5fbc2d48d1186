#include "renderer/core/duration_text.h"

#include <algorithm>
#include <cmath>

#include <fmt/core.h>

namespace versor {

std::string formatSeconds(double seconds) {
    if (!std::isfinite(seconds)) return "unknown";
    const std::string sign = seconds < 0 ? "-" : "";
    const double length = std::fabs(seconds);
    if (length < 59.95) return fmt::format("{}{:.1f} s", sign, length);
    // In doubles, so that no duration overflows an integer.
    const double whole = std::max(60.0, std::floor(length));
    const double s = std::fmod(whole, 60.0), minutes = std::floor(whole / 60.0);
    if (whole < 3600) return fmt::format("{}{:.0f}:{:02.0f} min", sign, minutes, s);
    return fmt::format("{}{:.0f}:{:02.0f}:{:02.0f} h", sign, std::floor(whole / 3600.0), std::fmod(minutes, 60.0), s);
}

}  // namespace versor
