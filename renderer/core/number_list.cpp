#include "renderer/core/number_list.h"

#include <cstdlib>
#include <regex>
#include <string>

namespace versor {

std::optional<std::vector<double>> parseNumberList(std::string_view text) {
    static const std::regex number(R"(\s*[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?\s*)");
    std::vector<double> numbers;
    std::size_t start = 0;
    while (true) {
        const std::size_t end = std::min(text.find(',', start), text.size());
        const std::string part(text.substr(start, end - start));
        if (!std::regex_match(part, number)) return std::nullopt;
        numbers.push_back(std::strtod(part.c_str(), nullptr));  // inf, not out_of_range, past DBL_MAX
        if (end == text.size()) return numbers;
        start = end + 1;
    }
}

}  // namespace versor
