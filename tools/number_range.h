// CLI11's Range check with numbers as a person writes them: "--elevation: expected -89 to 89,
// found 95", and "in [-89, 89]" in --help, where CLI11 prints "-89.000000 to 89.000000".
#pragma once

#include <string>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

namespace versor::tools {

template <typename T>
CLI::Validator numberRange(T min, T max) {
    return CLI::Validator(
        [min, max](std::string& text) -> std::string {
            T value{};
            if (!CLI::detail::lexical_cast(text, value)) return fmt::format("expected a number, found \"{}\"", text);
            if (!(value >= min && value <= max)) return fmt::format("expected {} to {}, found {}", min, max, text);
            return {};
        },
        fmt::format("in [{}, {}]", min, max));
}

}  // namespace versor::tools
