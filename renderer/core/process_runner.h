// Running an external program without a shell: ffmpeg for the turntable's previews, Slurm's
// sbatch and squeue for the farm. The arguments go to it as they are, so no path or pattern is
// ever re-parsed by /bin/sh. One posix_spawn runner, stdin from /dev/null; what the program
// prints is either appended to a log file or kept in memory.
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
    /// "exit status 1" or "killed by signal 9", for messages.
    std::string describeExit() const;
};

/// How a process ended and what it printed.
struct CapturedProcess : ProcessExit {
    std::string out;
    std::string err;
};

/// Runs `executable` with `arguments` (argv[1..]; argv[0] is the executable's path), with its
/// stdout and stderr appended to `logPath`, and waits for it. Throws versor::Error when it cannot
/// be started.
ProcessExit runProcess(const std::filesystem::path& executable, const std::vector<std::string>& arguments,
                       const std::filesystem::path& logPath);

/// Runs `executable` with `arguments` as runProcess does and waits for it, keeping its stdout
/// and stderr (both read as they come, so neither can fill its pipe and block the program).
/// Throws versor::Error when it cannot be started.
CapturedProcess runCaptured(const std::filesystem::path& executable, const std::vector<std::string>& arguments);

}  // namespace versor
