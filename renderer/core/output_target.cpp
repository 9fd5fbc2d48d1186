#include "renderer/core/output_target.h"

#include <sys/stat.h>

#include <optional>

#include <fmt/format.h>

#include "renderer/core/error.h"
#include "renderer/core/input_file.h"
#include "renderer/core/run_inputs.h"

namespace versor {

void checkOutputTarget(const std::string& path) {
    struct stat info {};
    if (::lstat(path.c_str(), &info) != 0) return;
    if (S_ISLNK(info.st_mode))
        throw IoError(path,
                      "is a symbolic link; Versor does not replace a link or write through it (name the file "
                      "it points to, or remove the link)");
    if (!S_ISREG(info.st_mode))
        throw IoError(path, fmt::format("exists and is {}, not a regular file; Versor replaces only regular files",
                                        fileTypeName(info.st_mode)));
    if (const std::optional<std::string> input = runInputAt(path))
        throw IoError(path, *input == path
                                ? std::string("is an input of this run; refusing to overwrite it")
                                : fmt::format("is an input of this run ({}); refusing to overwrite it", *input));
}

}  // namespace versor
