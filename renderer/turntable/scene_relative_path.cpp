#include "renderer/turntable/scene_relative_path.h"

#include <algorithm>
#include <iterator>

namespace versor {

namespace fs = std::filesystem;

std::string pathSeenFrom(const fs::path& path, const fs::path& folder) {
    const fs::path absolute = fs::weakly_canonical(fs::absolute(path));
    const fs::path base = fs::weakly_canonical(fs::absolute(folder.empty() ? fs::path(".") : folder));
    const fs::path relative = absolute.lexically_relative(base);
    const auto ups = std::count(relative.begin(), relative.end(), fs::path(".."));
    const fs::path below = base.relative_path();
    const auto depth = std::distance(below.begin(), below.end());
    if (relative.empty() || (ups > 0 && ups >= depth)) return absolute.generic_string();
    return relative.generic_string();
}

}  // namespace versor
