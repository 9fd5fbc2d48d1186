#include "renderer/turntable/turntable_background.h"

#include <cmath>
#include <cstdlib>
#include <optional>
#include <regex>
#include <vector>

#include <fmt/format.h>

#include "renderer/core/number_list.h"
#include "renderer/core/usage_error.h"
#include "renderer/image/srgb.h"

namespace versor {

namespace {

UsageError badBackground(const std::string& text) {
    return UsageError(fmt::format(
        "--background: expected transparent, a linear colour R,G,B such as 0.2,0.2,0.25, or an sRGB hex colour "
        "such as #334455, found \"{}\"",
        text));
}

// "#RGB" or "#RRGGBB": each digit pair (or doubled digit) an sRGB code from 0 to 255.
Rgb hexColor(const std::string& digits) {
    const std::size_t width = digits.size() / 3;
    double channel[3];
    for (std::size_t i = 0; i < 3; ++i) {
        std::string pair = digits.substr(i * width, width);
        if (width == 1) pair += pair;
        channel[i] = srgbToLinear(double(std::strtol(pair.c_str(), nullptr, 16)) / 255.0);
    }
    return Rgb(float(channel[0]), float(channel[1]), float(channel[2]));
}

}  // namespace

TurntableBackground parseTurntableBackground(const std::string& text) {
    TurntableBackground background;
    if (text == "transparent") {
        background.kind = TurntableBackground::Kind::Transparent;
        return background;
    }
    static const std::regex hex(R"(#([0-9a-fA-F]{3}|[0-9a-fA-F]{6}))");
    std::smatch match;
    background.kind = TurntableBackground::Kind::Color;
    if (std::regex_match(text, match, hex)) {
        background.color = hexColor(match[1].str());
        return background;
    }
    const std::optional<std::vector<double>> channel = parseNumberList(text);
    if (!channel || channel->size() != 3) throw badBackground(text);
    for (const double c : *channel) {
        if (!(c >= 0.0)) throw badBackground(text);
        if (!std::isfinite(float(c)))
            throw UsageError(fmt::format("--background: the colour \"{}\" has a value too large for a float", text));
    }
    background.color = Rgb(float((*channel)[0]), float((*channel)[1]), float((*channel)[2]));
    return background;
}

}  // namespace versor
