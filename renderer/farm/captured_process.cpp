#include "renderer/farm/captured_process.h"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include <fmt/format.h>

#include "renderer/core/error.h"
#include "renderer/turntable/process_runner.h"

extern char** environ;

namespace versor {

namespace {

// Closes the descriptors it holds when it goes out of scope.
struct Pipe {
    int fd[2] = {-1, -1};
    ~Pipe() {
        for (int f : fd)
            if (f >= 0) ::close(f);
    }
    void closeEnd(int end) {
        if (fd[end] >= 0) ::close(fd[end]);
        fd[end] = -1;
    }
};

// Reads both pipes until both are closed, so that neither child stream can fill and block.
void drain(Pipe& out, Pipe& err, CapturedProcess& result) {
    char buffer[4096];
    while (out.fd[0] >= 0 || err.fd[0] >= 0) {
        pollfd fds[2] = {{out.fd[0], POLLIN, 0}, {err.fd[0], POLLIN, 0}};
        if (::poll(fds, 2, -1) < 0) {
            if (errno == EINTR) continue;
            break;
        }
        for (int i = 0; i < 2; ++i) {
            Pipe& pipe = i == 0 ? out : err;
            if (pipe.fd[0] < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
            const ssize_t n = ::read(pipe.fd[0], buffer, sizeof buffer);
            if (n > 0)
                (i == 0 ? result.out : result.err).append(buffer, static_cast<std::size_t>(n));
            else if (n == 0 || errno != EINTR)
                pipe.closeEnd(0);
        }
    }
}

}  // namespace

std::string CapturedProcess::describeExit() const {
    return signal != 0 ? fmt::format("killed by signal {}", signal) : fmt::format("exit status {}", status);
}

CapturedProcess runCaptured(const std::filesystem::path& executable, const std::vector<std::string>& arguments) {
    Pipe out, err;
    if (::pipe2(out.fd, O_CLOEXEC) != 0 || ::pipe2(err.fd, O_CLOEXEC) != 0)
        throw Error(fmt::format("cannot run {}: {}", executable.string(), std::strerror(errno)));
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, out.fd[1], 1);
    posix_spawn_file_actions_adddup2(&actions, err.fd[1], 2);
    std::vector<std::string> argvText{executable.string()};
    argvText.insert(argvText.end(), arguments.begin(), arguments.end());
    std::vector<char*> argv;
    for (std::string& a : argvText) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, executable.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (spawned != 0) throw Error(fmt::format("cannot run {}: {}", executable.string(), std::strerror(spawned)));
    out.closeEnd(1);
    err.closeEnd(1);
    CapturedProcess result;
    drain(out, err, result);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (WIFSIGNALED(status)) {
        result.status = -1;
        result.signal = WTERMSIG(status);
    } else {
        result.status = WEXITSTATUS(status);
    }
    return result;
}

std::filesystem::path requireProgram(const std::string& name) {
    const char* path = std::getenv("PATH");
    const std::string searchPath = path ? path : "";
    if (std::optional<std::filesystem::path> found = findProgram(name, searchPath)) return *found;
    throw Error(fmt::format("{} not found on PATH ({}): versor farm needs Slurm's client tools (sbatch, squeue); "
                            "install slurm-client or run it on a submit host of the cluster",
                            name, searchPath.empty() ? "empty" : searchPath));
}

}  // namespace versor
