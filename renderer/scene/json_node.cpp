#include "renderer/scene/json_node.h"

#include "renderer/core/warnings.h"
#include "renderer/scene/json_text.h"
#include "renderer/scene/nearest_name.h"

#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <cmath>

namespace versor {
namespace {

using json_text::quoteString;

// 2^63 as a double: the first value past the int64 range (and half the uint64 range).
constexpr double kTwoTo63 = 9223372036854775808.0;

// What an integer read expected, for a value outside [min, max] (T's range is [lowest,
// highest]): the tightest plain words for the side the value fell off, e.g. "a positive
// integer" or "an integer of at most 2147483647".
template <typename T>
std::string integerExpectation(T min, T max, T lowest, T highest, bool tooSmall) {
    if (tooSmall && max == highest) {
        if (min == 0) return "a non-negative integer";
        if (min == 1) return "a positive integer";
        return fmt::format("an integer of at least {}", min);
    }
    if (!tooSmall && min == lowest && lowest != 0) return fmt::format("an integer of at most {}", max);
    return fmt::format("an integer from {} to {}", min, max);
}

}  // namespace

std::string JsonNode::path() const { return m_document->pointer(m_entry); }

SourcePosition JsonNode::location() const { return m_document->position(entry().valueOffset); }

SourcePosition JsonNode::keyLocation() const { return m_document->position(entry().keyOffset); }

std::optional<std::string_view> JsonNode::key() const {
    if (entry().key == nullptr) return std::nullopt;
    return std::string_view(*entry().key);
}

JsonKind JsonNode::kind() const {
    switch (json().type()) {
        case nlohmann::json::value_t::boolean: return JsonKind::Boolean;
        case nlohmann::json::value_t::number_integer:
        case nlohmann::json::value_t::number_unsigned:
        case nlohmann::json::value_t::number_float: return JsonKind::Number;
        case nlohmann::json::value_t::string: return JsonKind::String;
        case nlohmann::json::value_t::array: return JsonKind::Array;
        case nlohmann::json::value_t::object: return JsonKind::Object;
        default: return JsonKind::Null;
    }
}

std::string JsonNode::describe() const {
    switch (kind()) {
        case JsonKind::Null: return "null";
        case JsonKind::Boolean: return json().get<bool>() ? "true" : "false";
        case JsonKind::Number: {
            // As the user wrote it ("1e3", "0.10"), not as a double prints.
            const std::string_view text = m_document->text();
            const std::size_t start = entry().valueOffset;
            const std::size_t end = json_text::runEndFrom(text, start, json_text::isNumberChar);
            return fmt::format("the number {}", text.substr(start, end - start));
        }
        case JsonKind::String: return "a string " + quoteString(json().get_ref<const std::string&>());
        case JsonKind::Array: return size() == 0 ? "an empty array" : fmt::format("an array of {}", size());
        case JsonKind::Object: return size() == 0 ? "an empty object" : "an object";
    }
    return "a value";
}

// ---- Children ----

const JsonNode& JsonNode::expectObject() const {
    if (!isObject()) throw expected("an object");
    return *this;
}

std::optional<JsonNode> JsonNode::find(std::string_view key) const {
    const std::span<const std::uint32_t> byKey = m_document->childrenByKey(entry());
    const auto keyOf = [this](std::uint32_t child) { return std::string_view(*m_document->entry(child).key); };
    const auto it = std::lower_bound(byKey.begin(), byKey.end(), key,
                                     [&](std::uint32_t child, std::string_view k) { return keyOf(child) < k; });
    if (it == byKey.end() || keyOf(*it) != key) return std::nullopt;
    return JsonNode(*m_document, *it);
}

JsonNode JsonNode::required(std::string_view key) const {
    if (const std::optional<JsonNode> member = expectObject().find(key)) return *member;
    std::vector<std::string_view> present;
    for (const JsonNode member : members()) present.push_back(*member.key());
    std::string message = fmt::format("missing required field {}", quoteString(key));
    if (const auto misspelt = nearestName(key, present)) {
        message += fmt::format(" (is {} a misspelling of it?)", quoteString(*misspelt));
    }
    throw error(std::move(message));
}

std::optional<JsonNode> JsonNode::optional(std::string_view key) const { return expectObject().find(key); }

bool JsonNode::has(std::string_view key) const { return expectObject().find(key).has_value(); }

JsonNode JsonNode::element(std::size_t index) const {
    if (!isArray()) throw expected("an array");
    if (index >= size()) throw expected(fmt::format("an array of at least {} elements", index + 1));
    return JsonNode(*m_document, m_document->children(entry())[index]);
}

JsonNode::Range JsonNode::elements() const {
    if (!isArray()) throw expected("an array");
    return Range(m_document, m_document->children(entry()));
}

JsonNode::Range JsonNode::members() const { return Range(m_document, m_document->children(expectObject().entry())); }

void JsonNode::allowKeys(std::span<const std::string_view> allowed) const {
    for (const JsonNode member : members()) {
        const std::string_view key = *member.key();
        if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
        std::string message = fmt::format("unknown key {}", quoteString(key));
        if (allowed.empty()) {
            message += "; this object takes no keys";
        } else if (const auto nearest = nearestName(key, allowed)) {
            message += fmt::format("; did you mean {}?", quoteString(*nearest));
        } else {
            message += "; valid keys are " + quotedList(allowed);
        }
        throw member.keyError(std::move(message));
    }
}

// ---- Typed reads ----

double JsonNode::numberExpecting(std::string_view what) const {
    if (!isNumber()) throw expected(what);
    const double value = json().get<double>();
    assert(std::isfinite(value));  // the parser rejects numbers beyond the double range (1e400)
    return value;
}

double JsonNode::number() const { return numberExpecting("a number"); }

double JsonNode::number(double min, double max) const {
    const std::string what = fmt::format("a number from {} to {}", min, max);
    const double value = numberExpecting(what);
    if (!(value >= min && value <= max)) throw expected(what);
    return value;
}

double JsonNode::nonNegativeNumber() const {
    const double value = numberExpecting("a non-negative number");
    if (!(value >= 0)) throw expected("a non-negative number");
    return value;
}

double JsonNode::positiveNumber() const {
    const double value = numberExpecting("a positive number");
    if (!(value > 0)) throw expected("a positive number");
    return value;
}

float JsonNode::floatNumber() const {
    constexpr std::string_view what = "a number within single-precision range (about ±3.4e38)";
    const double value = numberExpecting(what);
    if (std::abs(value) > double(std::numeric_limits<float>::max())) throw expected(what);
    return static_cast<float>(value);
}

std::int64_t JsonNode::signedInteger(std::int64_t min, std::int64_t max, std::int64_t lowest,
                                     std::int64_t highest) const {
    const nlohmann::json& value = json();
    std::int64_t result = 0;
    bool tooSmall = false;
    bool tooLarge = false;
    if (value.is_number_unsigned()) {
        const auto u = value.get<std::uint64_t>();
        tooLarge = u > std::uint64_t(std::numeric_limits<std::int64_t>::max());
        result = tooLarge ? 0 : std::int64_t(u);
    } else if (value.is_number_integer()) {
        result = value.get<std::int64_t>();
    } else if (value.is_number_float() && value.get<double>() == std::floor(value.get<double>())) {
        const double d = value.get<double>();
        tooSmall = d < -kTwoTo63;
        tooLarge = d >= kTwoTo63;
        result = tooSmall || tooLarge ? 0 : std::int64_t(d);
    } else {
        throw expected("an integer");
    }
    tooSmall = tooSmall || (!tooLarge && result < min);
    tooLarge = tooLarge || (!tooSmall && result > max);
    if (tooSmall || tooLarge) throw expected(integerExpectation(min, max, lowest, highest, tooSmall));
    return result;
}

std::uint64_t JsonNode::unsignedInteger(std::uint64_t min, std::uint64_t max, std::uint64_t highest) const {
    const nlohmann::json& value = json();
    std::uint64_t result = 0;
    bool tooSmall = false;
    bool tooLarge = false;
    if (value.is_number_unsigned()) {
        result = value.get<std::uint64_t>();
    } else if (value.is_number_integer()) {
        tooSmall = true;  // nlohmann stores non-negative integers as unsigned, so this is negative
    } else if (value.is_number_float() && value.get<double>() == std::floor(value.get<double>())) {
        const double d = value.get<double>();
        tooSmall = d < 0;
        tooLarge = d >= 2 * kTwoTo63;
        result = tooSmall || tooLarge ? 0 : std::uint64_t(d);
    } else {
        throw expected("an integer");
    }
    tooSmall = tooSmall || (!tooLarge && result < min);
    tooLarge = tooLarge || (!tooSmall && result > max);
    if (tooSmall || tooLarge) throw expected(integerExpectation<std::uint64_t>(min, max, 0, highest, tooSmall));
    return result;
}

const std::string& JsonNode::string() const {
    if (!isString()) throw expected("a string");
    return json().get_ref<const std::string&>();
}

bool JsonNode::boolean() const {
    if (!isBoolean()) throw expected("true or false");
    return json().get<bool>();
}

void JsonNode::readNumbers(double* values, std::size_t count, std::string_view expectedText) const {
    if (!isArray() || size() != count) throw expected(expectedText);
    const std::span<const std::uint32_t> children = m_document->children(entry());
    for (std::size_t i = 0; i < count; ++i) values[i] = JsonNode(*m_document, children[i]).number();
}

Vec2 JsonNode::vec2(std::string_view expectedText) const {
    const auto v = numbers<2>(expectedText);
    return {v[0], v[1]};
}

Vec3 JsonNode::vec3(std::string_view expectedText) const {
    const auto v = numbers<3>(expectedText);
    return {v[0], v[1], v[2]};
}

std::size_t JsonNode::oneOf(std::span<const std::string_view> allowed) const {
    const std::string choices = "one of " + quotedList(allowed);
    if (!isString()) throw expected(choices);
    const std::string& value = string();
    const auto it = std::find(allowed.begin(), allowed.end(), value);
    if (it != allowed.end()) return std::size_t(it - allowed.begin());
    std::string message = fmt::format("expected {}, found {}", choices, describe());
    if (const auto nearest = nearestName(value, allowed))
        message += fmt::format("; did you mean {}?", quoteString(*nearest));
    throw error(std::move(message));
}

// ---- Errors and warnings ----

SceneError JsonNode::error(std::string message) const {
    return m_document->error(entry().valueOffset, path(), std::move(message));
}

SceneError JsonNode::keyError(std::string message) const {
    return m_document->error(entry().keyOffset, path(), std::move(message));
}

SceneError JsonNode::expected(std::string_view what) const {
    return error(fmt::format("expected {}, found {}", what, describe()));
}

void JsonNode::warn(std::string message) const {
    versor::warn(m_document->diagnostic(Severity::Warning, entry().valueOffset, path(), std::move(message)));
}

}  // namespace versor
