// The two things the farm asks of Slurm, through its command-line tools run as programs (found
// on PATH): submit an array job (sbatch --parsable, whose output is the job id) and list the
// array tasks of a job still queued or running (squeue).
#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace versor {

/// The program `name` on $PATH. Throws versor::Error saying what to install or put on PATH when
/// there is none: `sbatch not found on PATH (...): versor farm needs Slurm's client tools ...`.
std::filesystem::path requireProgram(const std::string& name);

/// The job id in what `sbatch --parsable` printed: "1234" or "1234;cluster", with a trailing
/// newline. Throws versor::Error quoting the text when it holds no job id.
std::string parseSbatchJobId(std::string_view text);

/// Submits `script` as an array job: `sbatch --parsable --array=<arraySpec> <script>` (the
/// script changes to the job's folder itself). Returns the job id. Throws versor::Error when sbatch is not on PATH,
/// fails (quoting its stderr) or prints no job id.
std::string submitArrayJob(const std::filesystem::path& script, const std::string& arraySpec);

/// The array tasks in `squeueText` (the output of `squeue -h -r -o %i`), by array job id:
/// "1234_3" is task 3 of job 1234; a still-pending group "1234_[0-3,5%2]" is tasks 0-3 and 5.
/// Lines of other forms (a plain job "1235") are ignored.
std::map<std::string, std::set<std::size_t>> parseSqueueTasks(std::string_view squeueText);

/// The array tasks of the jobs named `jobName` that Slurm still has queued or running
/// (`squeue -h -r -o %i --name=<jobName>`), by array job id. Throws versor::Error when squeue is
/// not on PATH or fails.
std::map<std::string, std::set<std::size_t>> queuedArrayTasks(const std::string& jobName);

}  // namespace versor
