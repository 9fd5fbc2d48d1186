#include "renderer/core/run_inputs.h"

#include <sys/stat.h>

#include <mutex>
#include <vector>

namespace versor {

namespace {

struct FileId {
    dev_t device = 0;
    ino_t inode = 0;
    bool operator==(const FileId&) const = default;
};

std::optional<FileId> fileIdOf(const std::string& path) {
    struct stat info {};
    if (::stat(path.c_str(), &info) != 0) return std::nullopt;
    return FileId{info.st_dev, info.st_ino};
}

struct RunInput {
    std::string path;
    FileId id;
};

std::mutex g_mutex;
std::vector<RunInput> g_inputs;

}  // namespace

void registerRunInput(const std::string& path) {
    const std::optional<FileId> id = fileIdOf(path);
    if (!id) return;
    const std::lock_guard lock(g_mutex);
    for (const RunInput& input : g_inputs)
        if (input.id == *id && input.path == path) return;
    g_inputs.push_back({path, *id});
}

std::optional<std::string> runInputAt(const std::string& path) {
    const std::optional<FileId> id = fileIdOf(path);
    if (!id) return std::nullopt;
    const std::lock_guard lock(g_mutex);
    for (const RunInput& input : g_inputs)
        if (input.id == *id && fileIdOf(input.path) == id) return input.path;
    return std::nullopt;
}

}  // namespace versor
