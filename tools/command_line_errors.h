// What the user sees when the command line does not parse: the same "versor: error: ..." form as
// every other error, naming the subcommand, with a did-you-mean for a mistyped option or
// subcommand (as the scene loader gives for keys), and where to read the options.
#pragma once

#include <CLI/CLI.hpp>

namespace versor::tools {

/// Reports `error` from parsing `app`'s command line and returns the exit code: 0 for --help and
/// --version (printed as CLI11 prints them), 2 for every mistake.
int reportCommandLineError(CLI::App& app, const CLI::ParseError& error);

}  // namespace versor::tools
