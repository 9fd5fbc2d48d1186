// Running an external program (ffmpeg, for previews) without a shell: the arguments go to it as
// they are, so no path or pattern is ever re-parsed by /bin/sh.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace versor {

/// The first executable file called `program` in the colon-separated folder list `searchPath`
/// (PATH's format; an empty entry is the current folder), if any.
std::optional<std::filesystem::path> findProgram(const std::string& program, const std::string& searchPath);

/// How a finished process ended.
struct ProcessExit {
    /// The exit status, or -1 when it was killed by a signal.
    int status = 0;
    /// The signal that killed it, 0 if none.
    int signal = 0;
    bool succeeded() const { return status == 0 && signal == 0; }
};

/// Runs `executable` with `arguments` (argv[1..]; argv[0] is the executable's path), with stdin
/// from /dev/null, stdout and stderr appended to `logPath`, and waits for it. Throws
/// versor::Error when it cannot be started.
ProcessExit runProcess(const std::filesystem::path& executable, const std::vector<std::string>& arguments,
                       const std::filesystem::path& logPath);

}  // namespace versor
