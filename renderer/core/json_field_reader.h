// Reading the fields of Versor's own JSON files (the batch's plan file, the farm's job record,
// the batch reports the farm reads back), so that every complaint names the file, the JSON path
// of the field ("jobs[1].frames[3]"), what was expected and what was found, the same way. Generic,
// so in core: the batch and the farm both read with it, and neither includes the other's.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "renderer/core/json_output.h"

namespace versor {

/// The JSON path of `key` inside the value at `where` ("jobs[0].scene"; "format" at the top,
/// whose `where` is "").
inline std::string jsonFieldPath(const std::string& where, const std::string& key) {
    return where.empty() ? key : where + "." + key;
}

/// Reads fields of one JSON file named `origin`; throws `ErrorType` (a versor::Error)
/// `<origin>: <path>: <what>` for a missing field or one of another type.
template <typename ErrorType>
class JsonFieldReader {
public:
    explicit JsonFieldReader(std::string origin) : m_origin(std::move(origin)) {}

    /// Throws `<origin>: <where>: <what>` (just `<origin>: <what>` when `where` is empty).
    [[noreturn]] void fail(const std::string& where, const std::string& what) const {
        throw ErrorType(where.empty() ? fmt::format("{}: {}", m_origin, what)
                                      : fmt::format("{}: {}: {}", m_origin, where, what));
    }

    /// The field `key` of the object at `where`.
    const nlohmann::json& member(const nlohmann::json& object, const std::string& where, const char* key) const {
        if (!object.is_object()) fail(where, fmt::format("expected an object, found {}", object.type_name()));
        const auto it = object.find(key);
        if (it == object.end()) fail(where, fmt::format("expected a field \"{}\", found none", key));
        return *it;
    }

    /// The field `key` as an array (of any length).
    const nlohmann::json& array(const nlohmann::json& object, const std::string& where, const char* key) const {
        const nlohmann::json& value = member(object, where, key);
        if (!value.is_array())
            fail(jsonFieldPath(where, key), fmt::format("expected an array, found {}", shortDump(value)));
        return value;
    }

    /// The string `value` at `where`.
    std::string text(const nlohmann::json& value, const std::string& where) const {
        if (!value.is_string()) fail(where, fmt::format("expected a string, found {}", shortDump(value)));
        return value.get<std::string>();
    }
    std::string text(const nlohmann::json& object, const std::string& where, const char* key) const {
        return text(member(object, where, key), jsonFieldPath(where, key));
    }
    /// A string or null ("" for null).
    std::string textOrNull(const nlohmann::json& object, const std::string& where, const char* key) const {
        const nlohmann::json& value = member(object, where, key);
        return value.is_null() ? std::string() : text(value, jsonFieldPath(where, key));
    }

    /// A whole number from 0 on.
    std::size_t count(const nlohmann::json& object, const std::string& where, const char* key) const {
        const nlohmann::json& value = member(object, where, key);
        if (!value.is_number_unsigned() && !(value.is_number_integer() && value.get<std::int64_t>() >= 0))
            fail(jsonFieldPath(where, key), fmt::format("expected a whole number, found {}", shortDump(value)));
        return value.get<std::size_t>();
    }

    /// Any number.
    double number(const nlohmann::json& object, const std::string& where, const char* key) const {
        const nlohmann::json& value = member(object, where, key);
        if (!value.is_number())
            fail(jsonFieldPath(where, key), fmt::format("expected a number, found {}", shortDump(value)));
        return value.get<double>();
    }

    /// true or false.
    bool boolean(const nlohmann::json& object, const std::string& where, const char* key) const {
        const nlohmann::json& value = member(object, where, key);
        if (!value.is_boolean())
            fail(jsonFieldPath(where, key), fmt::format("expected true or false, found {}", shortDump(value)));
        return value.get<bool>();
    }

    /// The array field `key` of strings.
    std::vector<std::string> texts(const nlohmann::json& object, const std::string& where, const char* key) const {
        const nlohmann::json& list = array(object, where, key);
        std::vector<std::string> result;
        result.reserve(list.size());
        for (std::size_t i = 0; i < list.size(); ++i)
            result.push_back(text(list[i], fmt::format("{}[{}]", jsonFieldPath(where, key), i)));
        return result;
    }

private:
    // A value as found, cut short: a whole array in a message helps nobody.
    static std::string shortDump(const nlohmann::json& value) {
        std::string text = dumpJson(value);
        return text.size() <= 60 ? text : text.substr(0, 57) + "...";
    }

    std::string m_origin;
};

}  // namespace versor
