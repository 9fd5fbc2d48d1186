// A light cursor into a JsonDocument that the scene loader walks with. Every read states what it
// expected and throws a SceneError at the value's place if it finds something else, so the
// loader never formats a location itself:
//
//     const JsonDocument document = JsonDocument::fromFile(path);
//     const JsonNode camera = document.root().required("camera");
//     camera.allowKeys({"position", "look_at", "fov"});  // "postion": did you mean "position"?
//     const Vec3 position = camera.required("position").vec3();
//     const double fov = camera.has("fov") ? camera.required("fov").number(1, 179) : 45.0;
//     for (const JsonNode object : document.root().required("objects").elements()) {
//         const auto q = object.required("orientation").numbers4("a quaternion [x, y, z, w] of 4 numbers");
//         const JsonNode material = object.required("material");
//         if (!materials.contains(material.string())) throw material.error("no such material; " + nameHint(...));
//     }
#pragma once

#include "renderer/math/vec2.h"
#include "renderer/math/vec3.h"
#include "renderer/scene/json_document.h"
#include "renderer/scene/scene_error.h"

#include <nlohmann/json.hpp>

#include <array>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace versor {

/// The six kinds of JSON value.
enum class JsonKind { Null, Boolean, Number, String, Array, Object };

/// A value in a JsonDocument, with its place (path and source position). Cheap to copy (a
/// pointer and an index); valid while its document lives. All reads are const and thread-safe.
class JsonNode {
public:
    class Range;

    /// The document this node belongs to.
    const JsonDocument& document() const { return *m_document; }
    /// The value itself.
    const nlohmann::json& json() const { return *entry().value; }
    /// RFC 6901 JSON pointer, e.g. "/objects/2/orientation"; "" for the top-level value.
    std::string path() const;
    /// Where the value starts (its first character).
    SourcePosition location() const;
    /// Where the member's key starts (its opening quote); location() for array elements and the root.
    SourcePosition keyLocation() const;
    /// The member's key, or nothing for array elements and the root.
    std::optional<std::string_view> key() const;

    JsonKind kind() const;
    bool isNull() const { return json().is_null(); }
    bool isBoolean() const { return json().is_boolean(); }
    bool isNumber() const { return json().is_number(); }
    bool isString() const { return json().is_string(); }
    bool isArray() const { return json().is_array(); }
    bool isObject() const { return json().is_object(); }
    /// The value in words for "found ..." messages: "null", "true", "the number 3.5" (as written
    /// in the file), "a string \"abc\"", "an array of 3", "an empty array", "an object".
    std::string describe() const;
    /// Number of elements or members; 0 for other kinds.
    std::size_t size() const { return entry().childCount; }

    // ---- Children (document order) ----

    /// The member `key` of this object. Throws if this is not an object or has no such member
    /// ("missing required field", pointing at the object, with a hint if a key is misspelled).
    JsonNode required(std::string_view key) const;
    /// The member `key` if this object has it. Throws if this is not an object.
    std::optional<JsonNode> optional(std::string_view key) const;
    /// Whether this object has the member `key`. Throws if this is not an object.
    bool has(std::string_view key) const;
    /// Element `index` of this array. Throws if this is not an array or is too short.
    JsonNode element(std::size_t index) const;
    /// The elements of this array. Throws if this is not an array.
    Range elements() const;
    /// The members of this object, each a node whose key() is set. Throws if this is not an object.
    Range members() const;
    /// Throws at the first member (in document order) whose key is not in `allowed`, suggesting
    /// the nearest allowed key ("did you mean \"position\"?") or listing them all. Throws if this
    /// is not an object.
    void allowKeys(std::span<const std::string_view> allowed) const;
    void allowKeys(std::initializer_list<std::string_view> allowed) const {
        allowKeys(std::span<const std::string_view>(allowed.begin(), allowed.size()));
    }

    // ---- Typed reads: each throws a SceneError "expected ..., found ..." on mismatch ----

    /// Any number. (Always finite: numbers beyond the double range are rejected when parsing.)
    double number() const;
    /// A number in [min, max].
    double number(double min, double max) const;
    /// A number >= 0.
    double nonNegativeNumber() const;
    /// A number > 0.
    double positiveNumber() const;
    /// A number that stays finite in single precision (|x| <= about 3.4e38), as a float.
    float floatNumber() const;
    /// An integer in [min, max] (default: T's range). A number written with a fraction or
    /// exponent is accepted when its value is integral ("16.0", "1e3").
    template <std::integral T = int>
    T integer(T min = std::numeric_limits<T>::min(), T max = std::numeric_limits<T>::max()) const {
        static_assert(!std::is_same_v<T, bool>, "read a bool with boolean()");
        constexpr T lowest = std::numeric_limits<T>::min();
        constexpr T highest = std::numeric_limits<T>::max();
        if constexpr (std::is_signed_v<T>) {
            return static_cast<T>(signedInteger(min, max, lowest, highest));
        } else {
            return static_cast<T>(unsignedInteger(min, max, highest));
        }
    }
    /// A string.
    const std::string& string() const;
    /// true or false.
    bool boolean() const;
    /// An array of exactly N numbers; `expected` describes it in errors, e.g. "a quaternion
    /// [x, y, z, w] of 4 numbers".
    template <std::size_t N>
    std::array<double, N> numbers(std::string_view expected) const {
        std::array<double, N> values{};
        readNumbers(values.data(), N, expected);
        return values;
    }
    /// [x, y] as a Vec2.
    Vec2 vec2(std::string_view expected = "an array of 2 numbers [x, y]") const;
    /// [x, y, z] as a Vec3.
    Vec3 vec3(std::string_view expected = "an array of 3 numbers [x, y, z]") const;
    /// An array of 4 numbers (a quaternion, a colour with alpha, ...).
    std::array<double, 4> numbers4(std::string_view expected = "an array of 4 numbers") const {
        return numbers<4>(expected);
    }
    /// A string from `allowed`; returns its index. The error lists the allowed values and
    /// suggests the nearest one.
    std::size_t oneOf(std::span<const std::string_view> allowed) const;
    std::size_t oneOf(std::initializer_list<std::string_view> allowed) const {
        return oneOf(std::span<const std::string_view>(allowed.begin(), allowed.size()));
    }
    /// A string naming one of the table's values: enumeration<Shape>({{"mesh", Shape::Mesh}, ...}).
    template <typename E>
    E enumeration(std::initializer_list<std::pair<std::string_view, E>> table) const {
        std::vector<std::string_view> names;
        names.reserve(table.size());
        for (const auto& entry : table) names.push_back(entry.first);
        return std::data(table)[oneOf(names)].second;
    }

    // ---- The loader's own checks, in the same format ----

    /// An error at this value: "file:line:col: error: <path>: <message>" plus the line and a caret.
    SceneError error(std::string message) const;
    /// An error at this member's key (e.g. a key that conflicts with another).
    SceneError keyError(std::string message) const;
    /// "expected <what>, found <describe()>" at this value.
    SceneError expected(std::string_view what) const;
    /// Reports a warning at this value to the current warning sink (core/warnings.h).
    void warn(std::string message) const;

private:
    friend class JsonDocument;
    JsonNode(const JsonDocument& document, std::uint32_t entry) : m_document(&document), m_entry(entry) {}

    const JsonDocument::Entry& entry() const { return m_document->entry(m_entry); }
    const JsonNode& expectObject() const;
    std::optional<JsonNode> find(std::string_view key) const;
    double numberExpecting(std::string_view what) const;
    // [min, max] is the range asked for, [lowest, highest] the C++ type's (for the message).
    std::int64_t signedInteger(std::int64_t min, std::int64_t max, std::int64_t lowest, std::int64_t highest) const;
    std::uint64_t unsignedInteger(std::uint64_t min, std::uint64_t max, std::uint64_t highest) const;
    void readNumbers(double* values, std::size_t count, std::string_view expected) const;

    const JsonDocument* m_document;
    std::uint32_t m_entry;
};

/// The children of an array or object in document order, for range-for.
class JsonNode::Range {
public:
    /// A forward iterator yielding JsonNode values (by value, so to C++17 algorithms it is an
    /// input iterator, like the iterators of std::views::iota).
    class Iterator {
    public:
        using iterator_concept = std::forward_iterator_tag;
        using iterator_category = std::input_iterator_tag;
        using value_type = JsonNode;
        using difference_type = std::ptrdiff_t;
        using pointer = void;
        using reference = JsonNode;

        Iterator() = default;
        JsonNode operator*() const { return JsonNode(*m_document, *m_at); }
        Iterator& operator++() {
            ++m_at;
            return *this;
        }
        Iterator operator++(int) {
            Iterator before = *this;
            ++m_at;
            return before;
        }
        friend bool operator==(const Iterator& a, const Iterator& b) { return a.m_at == b.m_at; }

    private:
        friend class Range;
        Iterator(const JsonDocument* document, const std::uint32_t* at) : m_document(document), m_at(at) {}
        const JsonDocument* m_document = nullptr;
        const std::uint32_t* m_at = nullptr;
    };

    Iterator begin() const { return Iterator(m_document, m_children.data()); }
    Iterator end() const { return Iterator(m_document, m_children.data() + m_children.size()); }
    std::size_t size() const { return m_children.size(); }
    bool empty() const { return m_children.empty(); }

private:
    friend class JsonNode;
    Range(const JsonDocument* document, std::span<const std::uint32_t> children)
        : m_document(document), m_children(children) {}
    const JsonDocument* m_document;
    std::span<const std::uint32_t> m_children;
};

}  // namespace versor
