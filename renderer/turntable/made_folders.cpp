#include "renderer/turntable/made_folders.h"

#include <unistd.h>

#include <fmt/format.h>

#include "renderer/core/error.h"

namespace versor {

namespace fs = std::filesystem;

namespace {

// The first folder of `folder`'s chain that does not exist yet (empty if all do), so that a
// failure can remove exactly the folders this run made.
fs::path firstMissingFolder(const fs::path& folder) {
    fs::path missing;
    for (fs::path p = fs::absolute(folder).lexically_normal(); !p.empty() && !fs::exists(p); p = p.parent_path()) {
        missing = p;
        if (p == p.parent_path()) break;
    }
    return missing;
}

}  // namespace

void MadeFolders::make(const fs::path& folder) {
    const fs::path missing = firstMissingFolder(folder);
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec) throw IoError(folder.string(), fmt::format("cannot create the folder: {}", ec.message()));
    if (!missing.empty()) m_made.push_back(missing);
    if (::access(folder.c_str(), W_OK) != 0) throw IoError(folder.string(), "the folder is not writable");
}

void MadeFolders::keep() { m_made.clear(); }

MadeFolders::~MadeFolders() {
    std::error_code ec;
    for (auto it = m_made.rbegin(); it != m_made.rend(); ++it) fs::remove_all(*it, ec);
}

}  // namespace versor
