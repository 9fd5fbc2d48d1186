#include "tools/interrupt.h"

#include <unistd.h>
#include <csignal>

namespace versor::tools {

namespace {

std::atomic<bool> g_interrupted{false};

void onSignal(int signal) {
    if (g_interrupted.exchange(true)) {
        std::signal(signal, SIG_DFL);
        std::raise(signal);
        return;
    }
    constexpr char kMessage[] = "\nversor: interrupted; finishing the tiles in flight (again to kill)\n";
    [[maybe_unused]] const auto written = write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
}

}  // namespace

const std::atomic<bool>& installInterruptHandler() {
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    return g_interrupted;
}

bool interrupted() { return g_interrupted.load(); }

}  // namespace versor::tools
