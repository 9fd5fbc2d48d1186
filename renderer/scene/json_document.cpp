#include "renderer/scene/json_document.h"

#include "renderer/core/input_file.h"
#include "renderer/scene/json_node.h"
#include "renderer/scene/json_syntax_error.h"
#include "renderer/scene/json_text.h"

#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <iterator>
#include <limits>
#include <utility>

namespace versor {
namespace {

using json_text::isNumberChar;
using json_text::openingQuoteBefore;
using json_text::quoteString;
using json_text::runStartBefore;

constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";

std::string readFile(const std::string& path) { return readInputDocument(path, kMaxJsonInputBytes, "the scene file"); }

std::vector<std::uint32_t> lineStartsOf(std::string_view text) {
    std::vector<std::uint32_t> starts{0};
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '\n') starts.push_back(static_cast<std::uint32_t>(i + 1));
    }
    return starts;
}

// RFC 6901: '~' is written "~0" and '/' is written "~1" inside a reference token.
void appendPointerToken(std::string& pointer, std::string_view token) {
    pointer += '/';
    for (const char c : token) {
        if (c == '~') {
            pointer += "~0";
        } else if (c == '/') {
            pointer += "~1";
        } else {
            pointer += c;
        }
    }
}

// At least the number of values in the text, and for valid JSON at most that number plus the
// empty containers: every value but the top-level one is announced by a ',', '[' or '{' outside
// strings (an object member by the one before its key). One quick pass over the text spares the
// entry table the copies of growing step by step.
std::size_t valueCountBound(std::string_view text) {
    std::size_t count = 1;
    bool inString = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (inString) {
            if (c == '\\') {
                ++i;
            } else if (c == '"') {
                inString = false;
            }
        } else if (c == '"') {
            inString = true;
        } else if (c == ',' || c == '[' || c == '{') {
            ++count;
        }
    }
    return count;
}

// An iterator over the text that records, in a place shared by all its copies, how far the
// lexer has read: nlohmann's iterator adapter reads each byte with * and then ++, never ahead.
class CountingIterator {
public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = char;
    using difference_type = std::ptrdiff_t;
    using pointer = const char*;
    using reference = const char&;

    CountingIterator() = default;
    CountingIterator(const char* at, const char** consumed) : m_at(at), m_consumed(consumed) {}

    reference operator*() const { return *m_at; }
    CountingIterator& operator++() {
        *m_consumed = ++m_at;
        return *this;
    }
    CountingIterator operator++(int) {
        CountingIterator before = *this;
        ++*this;
        return before;
    }
    friend bool operator==(const CountingIterator& a, const CountingIterator& b) { return a.m_at == b.m_at; }

private:
    const char* m_at = nullptr;
    const char** m_consumed = nullptr;
};

}  // namespace

// Builds the json value and the entry table from nlohmann's SAX events. At each event the lexer
// has read exactly the event's token, plus one look-ahead byte after a number; the token's
// first byte is found by scanning back from there.
class JsonDocumentBuilder {
public:
    using Json = nlohmann::json;

    explicit JsonDocumentBuilder(JsonDocument::Data& data) : m_data(data), m_consumed(data.text.data()) {}

    void parse() {
        checkEncoding();
        const std::size_t values = valueCountBound(text());
        m_data.entries.reserve(values);
        m_data.children.reserve(values);
        const char* begin = m_data.text.data();
        const CountingIterator first(begin, &m_consumed);
        const CountingIterator last(begin + m_data.text.size(), &m_consumed);
        [[maybe_unused]] const bool parsed = Json::sax_parse(first, last, this);
        assert(parsed && m_open.empty() && !m_data.entries.empty());  // every failure throws
    }

    // The SAX interface nlohmann calls.
    bool null() { return scalar(nullptr, consumed() - 4); }
    bool boolean(bool value) { return scalar(value, consumed() - (value ? 4 : 5)); }
    bool number_integer(Json::number_integer_t value) { return scalar(value, numberStart()); }
    bool number_unsigned(Json::number_unsigned_t value) { return scalar(value, numberStart()); }
    bool number_float(Json::number_float_t value, const std::string&) { return scalar(value, numberStart()); }
    bool string(std::string& value) { return scalar(std::move(value), openingQuoteBefore(text(), consumed() - 1)); }
    bool binary(Json::binary_t&) { return false; }  // only binary formats produce these
    bool start_object(std::size_t) { return openContainer(Json::object()); }
    bool start_array(std::size_t) { return openContainer(Json::array()); }
    bool key(std::string& name);
    bool end_object() { return closeContainer(); }
    bool end_array() { return closeContainer(); }
    bool parse_error(std::size_t position, const std::string& lastToken, const nlohmann::detail::exception& error);

private:
    struct Open {
        Json* value;
        std::uint32_t entry;
        std::size_t firstChild;  // into m_pendingChildren
        bool isObject;
    };

    std::string_view text() const { return m_data.text; }
    std::size_t consumed() const { return std::size_t(m_consumed - m_data.text.data()); }

    std::size_t numberStart() const {
        std::size_t end = consumed();
        if (end > 0 && !isNumberChar(text()[end - 1])) --end;  // the look-ahead the lexer gave back
        return runStartBefore(text(), end, isNumberChar);
    }

    void checkEncoding() const;
    [[noreturn]] void fail(std::size_t offset, std::string path, std::string message) const {
        throw SceneError(m_data.diagnostic(Severity::Error, offset, std::move(path), std::move(message)));
    }

    std::uint32_t newEntry(std::uint32_t parent, std::size_t offset);
    Json& beginValue(std::size_t offset);

    template <typename Value>
    bool scalar(Value&& value, std::size_t offset) {
        beginValue(offset) = std::forward<Value>(value);
        return true;
    }

    bool openContainer(Json empty);
    bool closeContainer();

    JsonDocument::Data& m_data;
    const char* m_consumed;
    std::vector<Open> m_open;
    // Children of all open containers, innermost last; a container's own run starts at its
    // Open::firstChild and moves to m_data.children when it closes.
    std::vector<std::uint32_t> m_pendingChildren;
    std::uint32_t m_pendingMember = JsonDocument::kNoEntry;  // member whose key was read last
    Json* m_pendingSlot = nullptr;
    std::uint32_t m_lastEntry = JsonDocument::kNoEntry;
};

void JsonDocumentBuilder::checkEncoding() const {
    const std::string_view all = text();
    if (all.size() >= std::numeric_limits<std::uint32_t>::max()) {
        fail(0, "", fmt::format("the file is too large for a scene file ({} bytes; at most 4 GiB)", all.size()));
    }
    if (all.starts_with("\xFF\xFE") || all.starts_with("\xFE\xFF")) {
        fail(0, "", "the file is UTF-16 encoded; scene files must be UTF-8");
    }
    // nlohmann would take a NUL byte for the end of the input and silently ignore the rest.
    if (const std::size_t nul = all.find('\0'); nul != std::string_view::npos) {
        fail(nul, "", "unexpected NUL byte (is this a binary file?)");
    }
}

std::uint32_t JsonDocumentBuilder::newEntry(std::uint32_t parent, std::size_t offset) {
    const auto index = static_cast<std::uint32_t>(m_data.entries.size());
    JsonDocument::Entry& entry = m_data.entries.emplace_back();
    entry.parent = parent;
    entry.keyOffset = entry.valueOffset = static_cast<std::uint32_t>(offset);
    if (!m_open.empty()) {
        entry.indexInParent = static_cast<std::uint32_t>(m_pendingChildren.size() - m_open.back().firstChild);
        m_pendingChildren.push_back(index);
    }
    return index;
}

JsonDocumentBuilder::Json& JsonDocumentBuilder::beginValue(std::size_t offset) {
    Json* slot = nullptr;
    if (m_open.empty()) {  // the top-level value
        m_lastEntry = newEntry(JsonDocument::kNoEntry, offset);
        slot = &m_data.root;
        m_data.entries[m_lastEntry].value = slot;
    } else if (!m_open.back().isObject) {
        // Element addresses are final only once the array stops growing: see closeContainer().
        Json::array_t& array = m_open.back().value->get_ref<Json::array_t&>();
        slot = &array.emplace_back();
        m_lastEntry = newEntry(m_open.back().entry, offset);
    } else {
        slot = m_pendingSlot;
        m_lastEntry = m_pendingMember;
        m_pendingMember = JsonDocument::kNoEntry;
    }
    m_data.entries[m_lastEntry].valueOffset = static_cast<std::uint32_t>(offset);
    return *slot;
}

bool JsonDocumentBuilder::openContainer(Json empty) {
    const std::size_t offset = consumed() - 1;
    if (m_open.size() >= JsonDocument::kMaxDepth) {
        fail(offset, "", fmt::format("objects and arrays nest deeper than {} levels", JsonDocument::kMaxDepth));
    }
    const bool isObject = empty.is_object();
    Json& slot = beginValue(offset);
    slot = std::move(empty);
    m_open.push_back({&slot, m_lastEntry, m_pendingChildren.size(), isObject});
    return true;
}

bool JsonDocumentBuilder::key(std::string& name) {
    const Open& object = m_open.back();
    const std::size_t offset = openingQuoteBefore(text(), consumed() - 1);
    auto [member, inserted] = object.value->get_ref<Json::object_t&>().try_emplace(std::move(name));
    if (!inserted) {
        for (std::size_t i = object.firstChild; i < m_pendingChildren.size(); ++i) {
            const JsonDocument::Entry& first = m_data.entries[m_pendingChildren[i]];
            if (*first.key != member->first) continue;
            std::string path = m_data.pointer(object.entry);
            appendPointerToken(path, member->first);
            const SourcePosition firstPosition = m_data.position(first.keyOffset);
            fail(offset, std::move(path),
                 fmt::format("duplicate key {}: the object already has it at line {}, column {}",
                             quoteString(member->first), firstPosition.line, firstPosition.column));
        }
    }
    m_pendingMember = newEntry(object.entry, offset);
    m_pendingSlot = &member->second;
    JsonDocument::Entry& entry = m_data.entries[m_pendingMember];
    entry.key = &member->first;
    entry.value = &member->second;
    return true;
}

bool JsonDocumentBuilder::closeContainer() {
    const Open closed = m_open.back();
    m_open.pop_back();
    const auto first = m_pendingChildren.begin() + std::ptrdiff_t(closed.firstChild);
    const auto count = static_cast<std::uint32_t>(m_pendingChildren.end() - first);
    std::vector<std::uint32_t>& children = m_data.children;
    std::vector<JsonDocument::Entry>& entries = m_data.entries;
    entries[closed.entry].childBegin = static_cast<std::uint32_t>(children.size());
    entries[closed.entry].childCount = count;
    children.insert(children.end(), first, m_pendingChildren.end());
    if (closed.isObject) {
        children.insert(children.end(), first, m_pendingChildren.end());
        std::sort(children.end() - count, children.end(),
                  [&](std::uint32_t a, std::uint32_t b) { return *entries[a].key < *entries[b].key; });
    } else {
        // The array is complete, so its elements will not move again. (Elements that are
        // themselves containers keep their contents on the heap, so their descendants' addresses
        // recorded earlier survived the array's reallocations.)
        const Json::array_t& array = closed.value->get_ref<const Json::array_t&>();
        for (std::uint32_t i = 0; i < count; ++i) entries[first[i]].value = &array[i];
    }
    m_pendingChildren.erase(first, m_pendingChildren.end());
    return true;
}

bool JsonDocumentBuilder::parse_error(std::size_t position, const std::string&,
                                      const nlohmann::detail::exception& error) {
    std::vector<SyntaxErrorContext::OpenContainer> open;
    for (const Open& container : m_open)
        open.push_back({container.isObject, m_data.entries[container.entry].valueOffset});
    SyntaxErrorContext context;
    context.text = text();
    context.position = position;
    context.id = error.id;
    context.what = error.what();
    context.open = open;
    context.rootComplete = m_open.empty() && !m_data.entries.empty();
    context.positionOf = [this](std::size_t offset) { return m_data.position(offset); };
    SyntaxErrorReport report = explainSyntaxError(context);
    fail(report.offset, "", std::move(report.message));
}

// ---- Data: positions, lines, pointers ----

SourcePosition JsonDocument::Data::position(std::size_t offset) const {
    offset = std::min(offset, text.size());
    const auto next = std::upper_bound(lineStarts.begin(), lineStarts.end(), offset);
    const auto line = static_cast<int>(next - lineStarts.begin());
    std::size_t start = lineStarts[std::size_t(line) - 1];
    // A byte order mark is invisible in editors, so columns start after it.
    if (line == 1 && std::string_view(text).starts_with(kByteOrderMark))
        start = std::min(offset, kByteOrderMark.size());
    int column = 1;
    for (std::size_t i = start; i < offset; ++i) {
        if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) ++column;  // skip UTF-8 continuation bytes
    }
    return {line, column};
}

std::string_view JsonDocument::Data::lineText(int line) const {
    if (line < 1 || std::size_t(line) > lineStarts.size()) return {};
    const std::size_t start = lineStarts[std::size_t(line) - 1];
    const std::size_t end = std::size_t(line) < lineStarts.size() ? lineStarts[std::size_t(line)] - 1 : text.size();
    std::string_view result = std::string_view(text).substr(start, end - start);
    if (result.ends_with('\r')) result.remove_suffix(1);
    if (line == 1 && result.starts_with(kByteOrderMark)) result.remove_prefix(kByteOrderMark.size());
    return result;
}

Diagnostic JsonDocument::Data::diagnostic(Severity severity, std::size_t offset, std::string path,
                                          std::string message) const {
    const SourcePosition where = position(offset);
    Diagnostic result;
    result.severity = severity;
    result.file = fileName;
    result.line = where.line;
    result.column = where.column;
    result.path = std::move(path);
    result.message = std::move(message);
    result.sourceLine = lineText(where.line);
    return result;
}

std::string JsonDocument::Data::pointer(std::uint32_t index) const {
    std::vector<std::uint32_t> chain;
    for (std::uint32_t at = index; entries[at].parent != kNoEntry; at = entries[at].parent) chain.push_back(at);
    std::string result;
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
        const Entry& e = entries[*it];
        if (e.key != nullptr) {
            appendPointerToken(result, *e.key);
        } else {
            result += fmt::format("/{}", e.indexInParent);
        }
    }
    return result;
}

// ---- JsonDocument ----

JsonDocument::JsonDocument(std::unique_ptr<Data> data) : m_data(std::move(data)) {}
JsonDocument::JsonDocument(JsonDocument&&) noexcept = default;
JsonDocument& JsonDocument::operator=(JsonDocument&&) noexcept = default;
JsonDocument::~JsonDocument() = default;

JsonDocument JsonDocument::fromFile(const std::string& path) { return fromString(readFile(path), path); }

JsonDocument JsonDocument::fromString(std::string text, std::string displayName) {
    auto data = std::make_unique<Data>();
    data->fileName = std::move(displayName);
    data->text = std::move(text);
    data->lineStarts = lineStartsOf(data->text);
    JsonDocumentBuilder(*data).parse();
    return JsonDocument(std::move(data));
}

const std::string& JsonDocument::fileName() const { return m_data->fileName; }
const std::string& JsonDocument::text() const { return m_data->text; }
const nlohmann::json& JsonDocument::json() const { return m_data->root; }
JsonNode JsonDocument::root() const { return JsonNode(*this, 0); }

SourcePosition JsonDocument::position(std::size_t offset) const { return m_data->position(offset); }
std::string_view JsonDocument::lineText(int line) const { return m_data->lineText(line); }

Diagnostic JsonDocument::diagnostic(Severity severity, std::size_t offset, std::string path,
                                    std::string message) const {
    return m_data->diagnostic(severity, offset, std::move(path), std::move(message));
}

SceneError JsonDocument::error(std::size_t offset, std::string path, std::string message) const {
    return SceneError(diagnostic(Severity::Error, offset, std::move(path), std::move(message)));
}

std::span<const std::uint32_t> JsonDocument::children(const Entry& e) const {
    return {m_data->children.data() + e.childBegin, e.childCount};
}

std::span<const std::uint32_t> JsonDocument::childrenByKey(const Entry& e) const {
    return {m_data->children.data() + e.childBegin + e.childCount, e.childCount};
}

std::string JsonDocument::pointer(std::uint32_t index) const { return m_data->pointer(index); }

}  // namespace versor
