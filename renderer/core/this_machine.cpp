#include "renderer/core/this_machine.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <sstream>

#include "renderer/core/fingerprint.h"

namespace versor {

std::string hostName() {
    char name[256] = {};
    if (::gethostname(name, sizeof name - 1) != 0) return "unknown-host";
    return name;
}

std::string bootId() {
    std::ifstream file("/proc/sys/kernel/random/boot_id", std::ios::binary);
    std::ostringstream text;
    text << file.rdbuf();
    std::string id = text.str();
    while (!id.empty() && (id.back() == '\n' || id.back() == ' ')) id.pop_back();
    return id;
}

const std::string& thisMachineToken() {
    static const std::string token = fingerprint(hostName() + "\n" + bootId()).substr(0, 8);
    return token;
}

bool processRuns(std::int64_t pid) { return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM); }

}  // namespace versor
