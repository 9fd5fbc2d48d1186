#include "renderer/core/command_line.h"

#include <string_view>

namespace versor {
namespace {

std::string& commandLine() {
    static std::string text;
    return text;
}

// As a POSIX shell reads it back: plain when every character is safe, else in single quotes,
// a quote inside written '\'' .
std::string shellQuoted(std::string_view argument) {
    constexpr std::string_view kSafe = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-+=./,:@%";
    if (!argument.empty() && argument.find_first_not_of(kSafe) == std::string_view::npos) return std::string(argument);
    std::string quoted = "'";
    for (const char c : argument) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
}

}  // namespace

void recordCommandLine(int argc, const char* const* argv) {
    std::string& text = commandLine();
    text.clear();
    for (int i = 0; i < argc; ++i) {
        if (i > 0) text += ' ';
        text += shellQuoted(argv[i]);
    }
}

const std::string& recordedCommandLine() { return commandLine(); }

}  // namespace versor
