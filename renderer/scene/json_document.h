// A parsed JSON scene file that remembers where every value and every key came from, so that an
// error found long after parsing (a wrong type, an unknown key, a material that does not exist)
// can still name the file, line and column and show the offending line with a caret.
//
// nlohmann::json keeps no positions, so the document is built from nlohmann's SAX events over an
// iterator that records how far the lexer has read; at each event the start of the token is
// recovered by scanning back over it in the text. Syntax errors, duplicate keys and numbers too
// large for a double become SceneErrors in plain words. Walk the document with JsonNode
// (json_node.h).
#pragma once

#include "renderer/core/diagnostic.h"
#include "renderer/scene/scene_error.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace versor {

class JsonNode;

/// A place in a text: 1-based line, and 1-based column counted in Unicode characters (UTF-8
/// code points; a tab counts as one; a byte order mark is not counted).
struct SourcePosition {
    int line = 1;
    int column = 1;
    friend bool operator==(const SourcePosition&, const SourcePosition&) = default;
};

/// An immutable parsed JSON file plus the source position of each value and key. Movable; nodes
/// taken from it stay valid while it lives (moving it keeps them valid too). Safe to read from
/// several threads at once.
class JsonDocument {
public:
    /// Objects and arrays may nest at most this deep; deeper input is an error rather than a risk
    /// to the stack of code that walks the document recursively.
    static constexpr std::size_t kMaxDepth = 256;

    /// Reads and parses a file. `path` is kept exactly as given for messages. Throws IoError
    /// naming the path and the reason if the file cannot be read, is not a regular file (refused
    /// before it is opened) or has more than kMaxJsonInputBytes (renderer/core/input_file.h),
    /// SceneError if it is not valid JSON or repeats a key within one object.
    static JsonDocument fromFile(const std::string& path);

    /// Parses `text` as if read from a file named `displayName` (for tests, or for scenes that do
    /// not come from a file). Throws SceneError like fromFile.
    static JsonDocument fromString(std::string text, std::string displayName);

    JsonDocument(JsonDocument&&) noexcept;
    JsonDocument& operator=(JsonDocument&&) noexcept;
    ~JsonDocument();

    /// The file name as given.
    const std::string& fileName() const;
    /// The whole source text.
    const std::string& text() const;
    /// The parsed value (objects are std::map, so iterating it is in key order, not document
    /// order; JsonNode iterates in document order).
    const nlohmann::json& json() const;
    /// A cursor on the top-level value.
    JsonNode root() const;

    /// Line and column of a byte offset into text(); offsets past the end give the end.
    SourcePosition position(std::size_t offset) const;
    /// The text of a 1-based line, without its line break (and without a trailing '\r').
    std::string_view lineText(int line) const;
    /// A diagnostic located at a byte offset, with the source line for the excerpt.
    Diagnostic diagnostic(Severity severity, std::size_t offset, std::string path, std::string message) const;
    /// diagnostic() as a SceneError, to throw.
    SceneError error(std::size_t offset, std::string path, std::string message) const;

private:
    friend class JsonNode;
    friend class JsonDocumentBuilder;

    static constexpr std::uint32_t kNoEntry = 0xFFFFFFFFu;

    // One per JSON value, in document order (entry 0 is the root).
    struct Entry {
        const nlohmann::json* value = nullptr;
        const std::string* key = nullptr;  // the member's name for object members, else null
        std::uint32_t valueOffset = 0;     // first byte of the value
        std::uint32_t keyOffset = 0;       // opening quote of the key; valueOffset if not a member
        std::uint32_t parent = kNoEntry;
        std::uint32_t indexInParent = 0;  // position among the parent's children, document order
        // Children are m_children[childBegin, childBegin + childCount) in document order; for an
        // object the same children sorted by key follow, for lookup by binary search.
        std::uint32_t childBegin = 0;
        std::uint32_t childCount = 0;
    };

    struct Data {
        std::string fileName;
        std::string text;
        nlohmann::json root;
        std::vector<Entry> entries;
        std::vector<std::uint32_t> children;
        std::vector<std::uint32_t> lineStarts;  // byte offset of each line's first byte

        SourcePosition position(std::size_t offset) const;
        std::string_view lineText(int line) const;
        Diagnostic diagnostic(Severity severity, std::size_t offset, std::string path, std::string message) const;
        std::string pointer(std::uint32_t index) const;
    };

    explicit JsonDocument(std::unique_ptr<Data> data);

    const Entry& entry(std::uint32_t index) const { return m_data->entries[index]; }
    std::span<const std::uint32_t> children(const Entry& e) const;
    std::span<const std::uint32_t> childrenByKey(const Entry& e) const;
    /// The RFC 6901 pointer of an entry, e.g. "/objects/2/orientation"; "" for the root.
    std::string pointer(std::uint32_t index) const;

    std::unique_ptr<Data> m_data;
};

}  // namespace versor
