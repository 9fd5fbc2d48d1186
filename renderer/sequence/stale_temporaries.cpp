#include "renderer/sequence/stale_temporaries.h"

#include <unistd.h>

#include <optional>
#include <system_error>

#include "renderer/core/this_machine.h"
#include "renderer/sequence/frame_resume.h"

namespace versor {

namespace {

namespace fs = std::filesystem;

bool writerIsGone(const fs::path& temporary, std::chrono::milliseconds staleAge) {
    const std::optional<AtomicTemporaryName> name = parseAtomicTemporaryName(temporary.filename().string());
    if (!name) return false;
    if (name->machine == thisMachineToken() && name->pid != ::getpid() && !processRuns(name->pid)) return true;
    std::error_code error;
    const fs::file_time_type modified = fs::last_write_time(temporary, error);
    return !error && fs::file_time_type::clock::now() - modified > staleAge;
}

}  // namespace

std::vector<fs::path> removeStaleTemporaries(const OutputPattern& pattern, std::chrono::milliseconds staleAge) {
    std::vector<fs::path> removed;
    // No folder (or a file where it should be): nothing was written there, and the frame's own
    // write says what is wrong, naming the frame.
    std::error_code folderError;
    if (!fs::is_directory(pattern.folder().empty() ? fs::path(".") : pattern.folder(), folderError)) return removed;
    for (const fs::path& temporary : leftoverTemporaries(pattern)) {
        std::error_code error;
        if (writerIsGone(temporary, staleAge) && fs::remove(temporary, error)) removed.push_back(temporary);
    }
    return removed;
}

}  // namespace versor
