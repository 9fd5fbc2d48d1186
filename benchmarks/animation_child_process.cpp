#include "benchmarks/animation_child_process.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "renderer/core/error.h"

extern char** environ;

namespace versor::bench {

namespace {

std::string systemError(const std::string& what, int error) {
    return fmt::format("animation_benchmark: {}: {}", what, std::strerror(error));
}

std::string selfPath() {
    std::string path(4096, '\0');
    const ssize_t n = readlink("/proc/self/exe", path.data(), path.size());
    if (n <= 0 || std::size_t(n) >= path.size()) throw Error(systemError("readlink /proc/self/exe", errno));
    path.resize(std::size_t(n));
    return path;
}

// Owns the two ends of a pipe.
struct Pipe {
    int ends[2] = {-1, -1};
    Pipe() {
        if (pipe(ends) != 0) throw Error(systemError("pipe", errno));
    }
    ~Pipe() {
        closeEnd(0);
        closeEnd(1);
    }
    void closeEnd(int i) {
        if (ends[i] >= 0) close(ends[i]);
        ends[i] = -1;
    }
};

// Owns posix_spawn's file actions.
struct SpawnActions {
    posix_spawn_file_actions_t actions;
    SpawnActions() { posix_spawn_file_actions_init(&actions); }
    ~SpawnActions() { posix_spawn_file_actions_destroy(&actions); }
};

// The "<field>:   <n> kB" line of /proc/self/status.
std::size_t statusKilobytes(const std::string& field) {
    std::ifstream status("/proc/self/status");
    std::string line;
    const std::string prefix = field + ":";
    while (std::getline(status, line)) {
        if (line.rfind(prefix, 0) != 0) continue;
        std::istringstream fields(line.substr(prefix.size()));
        std::size_t kilobytes = 0;
        std::string unit;
        if (fields >> kilobytes >> unit && unit == "kB") return kilobytes;
        throw Error(fmt::format("/proc/self/status: expected \"{} <n> kB\", found \"{}\"", prefix, line));
    }
    throw Error(fmt::format("/proc/self/status: no {} line (is this Linux with /proc mounted?)", field));
}

}  // namespace

std::size_t peakResidentKilobytes() { return statusKilobytes("VmHWM"); }

std::size_t residentKilobytes() { return statusKilobytes("VmRSS"); }

std::string runSelf(const std::vector<std::string>& arguments) {
    const std::string path = selfPath();
    std::vector<std::string> strings{path};
    strings.insert(strings.end(), arguments.begin(), arguments.end());
    std::vector<char*> argv;
    for (std::string& s : strings) argv.push_back(s.data());
    argv.push_back(nullptr);

    Pipe output;
    SpawnActions spawn;
    posix_spawn_file_actions_adddup2(&spawn.actions, output.ends[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&spawn.actions, output.ends[0]);
    posix_spawn_file_actions_addclose(&spawn.actions, output.ends[1]);
    pid_t pid = 0;
    if (const int error = posix_spawn(&pid, path.c_str(), &spawn.actions, nullptr, argv.data(), environ))
        throw Error(systemError("posix_spawn " + path, error));
    output.closeEnd(1);  // else the read below never sees end of file

    std::string text;
    char buffer[4096];
    for (;;) {
        const ssize_t n = read(output.ends[0], buffer, sizeof buffer);
        if (n > 0)
            text.append(buffer, std::size_t(n));
        else if (n == 0)
            break;
        else if (errno != EINTR)
            throw Error(systemError("reading the child's output", errno));
    }
    int status = 0;
    while (waitpid(pid, &status, 0) < 0)
        if (errno != EINTR) throw Error(systemError("waitpid", errno));
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw Error(fmt::format("animation_benchmark: the child process ({}) failed ({})", fmt::join(arguments, " "),
                                WIFEXITED(status) ? fmt::format("exit status {}", WEXITSTATUS(status))
                                                  : fmt::format("signal {}", WTERMSIG(status))));
    return text;
}

}  // namespace versor::bench
