// Every JSON text Versor writes (batch and compare reports, plans, claims, farm jobs, `--json`
// output) is made here. A path or an error excerpt may hold bytes that are not UTF-8, a Latin-1
// file name for one, and nlohmann's dump() throws type_error.316 on them unless told otherwise:
// a report must still be written, so such bytes become U+FFFD.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace versor {

/// `value` (a nlohmann::json or ordered_json) as JSON text, compact (indent < 0) or indented by
/// `indent` spaces, with every byte sequence that is not valid UTF-8 replaced by U+FFFD. Never
/// throws type_error.316.
template <typename Json>
std::string dumpJson(const Json& value, int indent = -1) {
    return value.dump(indent, ' ', false, Json::error_handler_t::replace);
}

/// Whether `text` is valid UTF-8, so that JSON (a scene file Versor writes, which must load
/// again) can carry it exactly.
inline bool isValidUtf8(const std::string& text) {
    try {
        static_cast<void>(nlohmann::json(text).dump());
        return true;
    } catch (const nlohmann::json::type_error&) {
        return false;
    }
}

}  // namespace versor
