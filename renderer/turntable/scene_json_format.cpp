#include "renderer/turntable/scene_json_format.h"

#include <cassert>
#include <cmath>

#include <fmt/format.h>

#include "renderer/core/json_output.h"

namespace versor {

namespace {

using Json = nlohmann::ordered_json;

std::string formatNumber(const Json& value) {
    if (!value.is_number_float()) return dumpJson(value);
    const double number = value.get<double>();
    assert(std::isfinite(number));
    std::string text = fmt::format("{:.12g}", number == 0.0 ? 0.0 : number);
    // JSON has no "1e+20" problem, but "inf"/"nan" cannot occur (asserted above).
    return text;
}

// The whole value on one line.
std::string inlineForm(const Json& value) {
    if (value.is_object()) {
        if (value.empty()) return "{}";
        std::string text = "{ ";
        bool first = true;
        for (const auto& [key, member] : value.items()) {
            if (!first) text += ", ";
            first = false;
            text += dumpJson(Json(key)) + ": " + inlineForm(member);
        }
        return text + " }";
    }
    if (value.is_array()) {
        std::string text = "[";
        for (std::size_t i = 0; i < value.size(); ++i) text += (i ? ", " : "") + inlineForm(value[i]);
        return text + "]";
    }
    return value.is_number() ? formatNumber(value) : dumpJson(value);
}

// `value` written from column `column` of a line whose indentation is `indent`; broken lines
// indent from `indent`.
std::string format(const Json& value, int indent, int column, int lineWidth) {
    std::string single = inlineForm(value);
    if ((!value.is_object() && !value.is_array()) || column + int(single.size()) <= lineWidth || value.empty())
        return single;
    const std::string inner(std::size_t(indent + 2), ' ');
    std::string text = value.is_object() ? "{\n" : "[\n";
    std::size_t i = 0;
    for (const auto& [key, member] : value.items()) {
        text += inner;
        int column = indent + 2;
        if (value.is_object()) {
            const std::string name = dumpJson(Json(key)) + ": ";
            text += name;
            column += int(name.size());
        }
        text += format(member, indent + 2, column, lineWidth);
        text += ++i < value.size() ? ",\n" : "\n";
    }
    return text + std::string(std::size_t(indent), ' ') + (value.is_object() ? "}" : "]");
}

}  // namespace

std::string formatSceneJson(const nlohmann::ordered_json& document, int lineWidth) {
    return format(document, 0, 0, lineWidth) + "\n";
}

}  // namespace versor
