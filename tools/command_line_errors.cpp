#include "tools/command_line_errors.h"

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "renderer/scene/nearest_name.h"

namespace versor::tools {
namespace {

// The subcommand the parse was in: the deepest one parsed, or the app itself.
CLI::App* commandParsed(CLI::App& app) {
    CLI::App* command = &app;
    for (std::vector<CLI::App*> parsed = app.get_subcommands(); !parsed.empty(); parsed = command->get_subcommands())
        command = parsed.front();
    return command;
}

// "versor render" for a subcommand, "versor" for the app.
std::string commandName(const CLI::App& app, const CLI::App& command) {
    return &command == &app ? std::string("versor") : "versor " + command.get_name();
}

// What a message about `command` starts with: "render: ", or nothing for the app.
std::string prefixOf(const CLI::App& app, const CLI::App& command) {
    return &command == &app ? std::string() : command.get_name() + ": ";
}

// Every spelling of every option of `command`: "--spp", "-o", ...
std::vector<std::string> optionNames(const CLI::App& command) {
    std::vector<std::string> names;
    for (const CLI::Option* option : command.get_options()) {
        for (const std::string& name : option->get_lnames()) names.push_back("--" + name);
        for (const std::string& name : option->get_snames()) names.push_back("-" + name);
    }
    return names;
}

// Why an argument left over was not taken, with a suggestion where one is close.
std::string leftOverArgument(const CLI::App& app, const CLI::App& command, const std::string& argument) {
    std::vector<std::string> owned;
    if (argument.starts_with("-")) {
        owned = optionNames(command);
    } else if (&command == &app) {
        for (const CLI::App* sub : app.get_subcommands({})) owned.push_back(sub->get_name());
    }
    const std::vector<std::string_view> candidates(owned.begin(), owned.end());
    const std::string written = argument.substr(0, argument.find('='));
    // An option far from every name gets no list: --help has them, with what they do.
    if (argument.starts_with("-")) {
        const auto near = nearestName(written, candidates);
        return fmt::format("unknown option \"{}\"{}", written,
                           near ? fmt::format("; did you mean \"{}\"?", *near) : "");
    }
    if (&command == &app) return fmt::format("unknown subcommand \"{}\"; {}", written, nameHint(written, candidates));
    return fmt::format("unexpected argument \"{}\" (a value without its option, or one too many)", argument);
}

}  // namespace

int reportCommandLineError(CLI::App& app, const CLI::ParseError& error) {
    if (error.get_exit_code() == 0) return app.exit(error);
    CLI::App* command = commandParsed(app);
    const std::string prefix = prefixOf(app, *command);
    if (dynamic_cast<const CLI::ExtrasError*>(&error)) {
        // Every mistyped option, and the first stray word (the rest often belong to it).
        bool strayReported = false;
        for (const std::string& argument : command->remaining()) {
            if (!argument.starts_with("-") && std::exchange(strayReported, true)) continue;
            fmt::print(stderr, "versor: error: {}{}\n", prefix, leftOverArgument(app, *command, argument));
        }
    } else {
        fmt::print(stderr, "versor: error: {}{}\n", prefix, error.what());
    }
    fmt::print(stderr, "versor: `{} --help` lists the options\n", commandName(app, *command));
    return 2;
}

int reportUsageError(CLI::App& app, const std::string& message) {
    CLI::App* command = commandParsed(app);
    fmt::print(stderr, "versor: error: {}{}\n", prefixOf(app, *command), message);
    fmt::print(stderr, "versor: `{} --help` lists the options\n", commandName(app, *command));
    return 2;
}

}  // namespace versor::tools
