// What the user sees when the command line does not parse: the same "versor: error: ..." form as
// every other error, naming the subcommand, with a did-you-mean for a mistyped option or
// subcommand (as the scene loader gives for keys), and where to read the options.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace versor::tools {

/// Reports `error` from parsing `app`'s command line and returns the exit code: 0 for --help and
/// --version (printed as CLI11 prints them), 2 for every mistake.
int reportCommandLineError(CLI::App& app, const CLI::ParseError& error);

/// Reports a bad command-line value found once the command runs (a UsageError: --rotate's
/// rotation, --background's colour, a frame outside the animation) in the same form, naming the
/// subcommand and where to read the options, and returns 2.
int reportUsageError(CLI::App& app, const std::string& message);

}  // namespace versor::tools
