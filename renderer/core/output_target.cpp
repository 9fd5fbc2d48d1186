#include "renderer/core/output_target.h"

#include <sys/stat.h>

#include <optional>

#include <fmt/format.h>

#include "renderer/core/error.h"
#include "renderer/core/run_inputs.h"

namespace versor {

namespace {

const char* kindOf(mode_t mode) {
    if (S_ISDIR(mode)) return "a folder";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
    if (S_ISSOCK(mode)) return "a socket";
    return "not a regular file";
}

}  // namespace

void checkOutputTarget(const std::string& path) {
    struct stat info {};
    if (::lstat(path.c_str(), &info) != 0) return;
    if (S_ISLNK(info.st_mode))
        throw IoError(path, "is a symbolic link; Versor does not replace a link or write through it (name the file "
                            "it points to, or remove the link)");
    if (!S_ISREG(info.st_mode))
        throw IoError(path, fmt::format("exists and is {}, not a regular file; Versor replaces only regular files",
                                        kindOf(info.st_mode)));
    if (const std::optional<std::string> input = runInputAt(path))
        throw IoError(path, *input == path ? std::string("is an input of this run; refusing to overwrite it")
                                           : fmt::format("is an input of this run ({}); refusing to overwrite it", *input));
}

}  // namespace versor
