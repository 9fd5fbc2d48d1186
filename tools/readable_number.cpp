#include "tools/readable_number.h"

#include <cstddef>

#include <fmt/format.h>

namespace versor::tools {

std::string readableNumber(double value, int decimals) {
    std::string text = fmt::format("{:.{}f}", value, decimals);
    if (text.find('.') != std::string::npos) {
        text.erase(text.find_last_not_of('0') + 1);
        if (text.back() == '.') text.pop_back();
    }
    return text == "-0" ? std::string("0") : text;
}

std::string alignedNumber(double value, int decimals, int integerWidth) {
    const std::string text = readableNumber(value, decimals);
    const std::size_t point = text.find('.');
    const std::size_t integerPart = point == std::string::npos ? text.size() : point;
    const std::size_t fractionPart = text.size() - integerPart;  // the point and its digits
    const auto pad = [](std::size_t width, std::size_t used) { return width > used ? width - used : 0; };
    return std::string(pad(static_cast<std::size_t>(integerWidth), integerPart), ' ') + text +
           std::string(pad(static_cast<std::size_t>(decimals) + 1, fractionPart), ' ');
}

}  // namespace versor::tools
