// Running a scheduler's command-line tool (sbatch, squeue) without a shell and keeping what it
// prints: the job id sbatch --parsable writes, the error it gives when it refuses a job.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace versor {

/// How a captured process ended and what it printed.
struct CapturedProcess {
    /// The exit status, or -1 when a signal killed it.
    int status = 0;
    /// The signal that killed it, 0 if none.
    int signal = 0;
    std::string out;
    std::string err;

    bool succeeded() const { return status == 0 && signal == 0; }
    /// "exit status 1" or "killed by signal 9", for messages.
    std::string describeExit() const;
};

/// Runs `executable` with `arguments` (argv[1..]), stdin from /dev/null, and waits for it,
/// keeping its stdout and stderr. Throws versor::Error when it cannot be started.
CapturedProcess runCaptured(const std::filesystem::path& executable, const std::vector<std::string>& arguments);

/// The program `name` on $PATH. Throws versor::Error saying what to install or put on PATH when
/// there is none: `sbatch not found on PATH (...): versor farm needs Slurm's client tools ...`.
std::filesystem::path requireProgram(const std::string& name);

}  // namespace versor
