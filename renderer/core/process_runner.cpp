#include "renderer/core/process_runner.h"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <fmt/format.h>

#include "renderer/core/error.h"

extern char** environ;

namespace versor {

namespace {

// The file actions a child starts with (stdin from /dev/null; the caller adds stdout and
// stderr), released when it goes out of scope.
class SpawnActions {
public:
    SpawnActions() {
        posix_spawn_file_actions_init(&m_actions);
        posix_spawn_file_actions_addopen(&m_actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    }
    ~SpawnActions() { posix_spawn_file_actions_destroy(&m_actions); }
    SpawnActions(const SpawnActions&) = delete;
    SpawnActions& operator=(const SpawnActions&) = delete;

    posix_spawn_file_actions_t* get() { return &m_actions; }

private:
    posix_spawn_file_actions_t m_actions;
};

// Starts `executable` with `arguments` after argv[0]. Throws versor::Error when it cannot.
pid_t spawn(const std::filesystem::path& executable, const std::vector<std::string>& arguments, SpawnActions& actions) {
    std::vector<std::string> argvText{executable.string()};
    argvText.insert(argvText.end(), arguments.begin(), arguments.end());
    std::vector<char*> argv;
    for (std::string& argument : argvText) argv.push_back(argument.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, executable.c_str(), actions.get(), nullptr, argv.data(), environ);
    if (spawned != 0) throw Error(fmt::format("{}: cannot start it: {}", executable.string(), std::strerror(spawned)));
    return pid;
}

// Waits for the child `pid` to end. Throws versor::Error when it cannot.
ProcessExit waitFor(pid_t pid, const std::filesystem::path& executable) {
    int wstatus = 0;
    while (::waitpid(pid, &wstatus, 0) < 0)
        if (errno != EINTR)
            throw Error(fmt::format("{}: lost track of it: {}", executable.string(), std::strerror(errno)));
    ProcessExit exit;
    if (WIFEXITED(wstatus)) exit.status = WEXITSTATUS(wstatus);
    if (WIFSIGNALED(wstatus)) {
        exit.status = -1;
        exit.signal = WTERMSIG(wstatus);
    }
    return exit;
}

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

std::optional<std::filesystem::path> findProgram(const std::string& program, const std::string& searchPath) {
    std::size_t start = 0;
    while (start <= searchPath.size()) {
        const std::size_t end = std::min(searchPath.find(':', start), searchPath.size());
        const std::string folder = searchPath.substr(start, end - start);
        const std::filesystem::path candidate = std::filesystem::path(folder.empty() ? "." : folder) / program;
        struct stat info {};
        if (::stat(candidate.c_str(), &info) == 0 && S_ISREG(info.st_mode) && ::access(candidate.c_str(), X_OK) == 0)
            return candidate;
        start = end + 1;
    }
    return std::nullopt;
}

std::string ProcessExit::describeExit() const {
    return signal != 0 ? fmt::format("killed by signal {}", signal) : fmt::format("exit status {}", status);
}

ProcessExit runProcess(const std::filesystem::path& executable, const std::vector<std::string>& arguments,
                       const std::filesystem::path& logPath) {
    SpawnActions actions;
    posix_spawn_file_actions_addopen(actions.get(), STDOUT_FILENO, logPath.c_str(), O_WRONLY | O_CREAT | O_APPEND,
                                     0644);
    posix_spawn_file_actions_adddup2(actions.get(), STDOUT_FILENO, STDERR_FILENO);
    return waitFor(spawn(executable, arguments, actions), executable);
}

CapturedProcess runCaptured(const std::filesystem::path& executable, const std::vector<std::string>& arguments) {
    Pipe out, err;
    if (::pipe2(out.fd, O_CLOEXEC) != 0 || ::pipe2(err.fd, O_CLOEXEC) != 0)
        throw Error(fmt::format("{}: cannot start it: {}", executable.string(), std::strerror(errno)));
    SpawnActions actions;
    posix_spawn_file_actions_adddup2(actions.get(), out.fd[1], STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(actions.get(), err.fd[1], STDERR_FILENO);
    const pid_t pid = spawn(executable, arguments, actions);
    out.closeEnd(1);
    err.closeEnd(1);
    CapturedProcess result;
    drain(out, err, result);
    static_cast<ProcessExit&>(result) = waitFor(pid, executable);
    return result;
}

}  // namespace versor
