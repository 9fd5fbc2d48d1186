// `versor compare TEST REFERENCE`: compares two images, two frame sequences or two folders of
// them as regression suites need, with idiff's thresholds and exit codes (0 match, 1 warning,
// 2 failure, 3 different sizes or channels, 4 a file that cannot be read or written), an
// optional statistical test for Monte Carlo noise, heat-maps, an HTML and a JSON report.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "renderer/compare/comparison.h"

namespace versor::tools {

struct CompareCommand {
    std::string test;
    std::string reference;
    std::string channels;
    CompareOptions options;
    bool warnGiven = false;
    bool warnRelativeGiven = false;
    std::optional<std::string> diffOut;
    std::optional<std::string> html;
    /// Set when --json was given; empty or "-" means stdout.
    std::optional<std::string> json;
    bool quiet = false;

    /// Adds the subcommand and its options to `app`.
    CLI::App* attach(CLI::App& app);
    /// Runs it; returns the exit code. Reports every error itself (the codes are compare's own).
    int run() const;
};

}  // namespace versor::tools
