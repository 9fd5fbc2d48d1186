// CLI11's IsMember check in the scene loader's words: "--euler: expected one of "XYZ", ...,
// found "xyz"; did you mean "XYZ"?", with the names listed in --help.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "renderer/scene/nearest_name.h"

namespace versor::tools {

inline CLI::Validator nameChoice(std::vector<std::string_view> names) {
    const std::string list = quotedList(names);
    return CLI::Validator(
        [names, list](std::string& text) -> std::string {
            for (const std::string_view name : names)
                if (text == name) return {};
            const auto near = nearestName(text, names);
            return fmt::format("expected one of {}, found \"{}\"{}", list, text,
                               near ? fmt::format("; did you mean \"{}\"?", *near) : "");
        },
        "one of " + list);
}

}  // namespace versor::tools
