// JsonDocument: source positions of every value and key, syntax errors in plain words at the
// right place, duplicate keys, unreadable files.
#include "renderer/scene/json_document.h"

#include "renderer/scene/json_node.h"
#include "tests/unit/scene/scene_test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace versor {
namespace {

using test::dataPath;
using test::parseError;

// Follows an RFC 6901 pointer (without escapes) through the document.
JsonNode at(const JsonDocument& document, const std::string& pointer) {
    JsonNode node = document.root();
    std::size_t start = 1;
    while (start <= pointer.size()) {
        const std::size_t end = std::min(pointer.find('/', start), pointer.size());
        const std::string token = pointer.substr(start, end - start);
        node = node.isArray() ? node.element(std::stoul(token)) : node.required(token);
        start = end + 1;
    }
    return node;
}

SourcePosition valueAt(const JsonDocument& document, const std::string& pointer) {
    return at(document, pointer).location();
}

SourcePosition keyAt(const JsonDocument& document, const std::string& pointer) {
    return at(document, pointer).keyLocation();
}

class JsonDocumentPositions : public ::testing::Test {
protected:
    const JsonDocument m_document = JsonDocument::fromFile(dataPath("positions.json"));
};

TEST_F(JsonDocumentPositions, KeysAndValuesOfObjectMembers) {
    EXPECT_EQ(valueAt(m_document, ""), (SourcePosition{1, 1}));
    EXPECT_EQ(keyAt(m_document, "/name"), (SourcePosition{2, 3}));
    EXPECT_EQ(valueAt(m_document, "/name"), (SourcePosition{2, 11}));
    EXPECT_EQ(keyAt(m_document, "/tabbed"), (SourcePosition{6, 2}));  // a tab is one column
    EXPECT_EQ(valueAt(m_document, "/tabbed"), (SourcePosition{6, 12}));
    EXPECT_EQ(valueAt(m_document, "/objects"), (SourcePosition{7, 14}));
    EXPECT_EQ(valueAt(m_document, "/objects/0"), (SourcePosition{8, 5}));
    EXPECT_EQ(keyAt(m_document, "/objects/0/type"), (SourcePosition{8, 6}));
    EXPECT_EQ(valueAt(m_document, "/objects/0/type"), (SourcePosition{8, 14}));
    EXPECT_EQ(keyAt(m_document, "/objects/0/radius"), (SourcePosition{8, 24}));
    EXPECT_EQ(valueAt(m_document, "/objects/0/radius"), (SourcePosition{8, 34}));  // a negative number
    EXPECT_EQ(keyAt(m_document, "/empty"), (SourcePosition{10, 3}));
    EXPECT_EQ(valueAt(m_document, "/empty"), (SourcePosition{10, 12}));
}

TEST_F(JsonDocumentPositions, ArrayElementsHaveNoSeparateKeyPosition) {
    EXPECT_EQ(keyAt(m_document, "/objects/0"), valueAt(m_document, "/objects/0"));
    EXPECT_EQ(keyAt(m_document, ""), (SourcePosition{1, 1}));
}

TEST_F(JsonDocumentPositions, AfterStringsWithEscapedQuotesAndBackslashes) {
    // "caf\u00e9 \"quoted\"" ends in an escaped quote right before the closing one.
    EXPECT_EQ(m_document.root().required("name").string(), "caf\u00e9 \"quoted\"");
    EXPECT_EQ(keyAt(m_document, "/next"), (SourcePosition{2, 35}));
    EXPECT_EQ(valueAt(m_document, "/next"), (SourcePosition{2, 43}));
    // "back\\" and "x\\" end in an escaped backslash, so their closing quotes are real.
    EXPECT_EQ(keyAt(m_document, "/back\\"), (SourcePosition{4, 3}));
    EXPECT_EQ(valueAt(m_document, "/back\\"), (SourcePosition{4, 13}));
}

TEST_F(JsonDocumentPositions, ColumnsCountCharactersAfterMultiByteUtf8) {
    EXPECT_EQ(keyAt(m_document, "/ünïcode"), (SourcePosition{3, 3}));
    EXPECT_EQ(valueAt(m_document, "/ünïcode"), (SourcePosition{3, 14}));  // 16 in bytes
    EXPECT_EQ(keyAt(m_document, "/after"), (SourcePosition{3, 21}));      // 27 in bytes
    EXPECT_EQ(valueAt(m_document, "/after"), (SourcePosition{3, 30}));    // 36 in bytes
}

TEST_F(JsonDocumentPositions, NestedArrays) {
    EXPECT_EQ(valueAt(m_document, "/nested"), (SourcePosition{5, 13}));
    EXPECT_EQ(valueAt(m_document, "/nested/0"), (SourcePosition{5, 14}));
    EXPECT_EQ(valueAt(m_document, "/nested/0/0"), (SourcePosition{5, 15}));  // number before ','
    EXPECT_EQ(valueAt(m_document, "/nested/0/1"), (SourcePosition{5, 18}));  // number before ']'
    EXPECT_EQ(valueAt(m_document, "/nested/1"), (SourcePosition{5, 22}));
    EXPECT_EQ(valueAt(m_document, "/nested/1/0"), (SourcePosition{5, 23}));
    EXPECT_EQ(valueAt(m_document, "/nested/1/1"), (SourcePosition{5, 26}));
    EXPECT_EQ(valueAt(m_document, "/nested/1/1/0"), (SourcePosition{5, 27}));
    EXPECT_EQ(valueAt(m_document, "/nested/1/1/1"), (SourcePosition{5, 34}));
    EXPECT_EQ(at(m_document, "/nested/1/1/0").number(), 45.0);
}

TEST_F(JsonDocumentPositions, PathsAreJsonPointers) {
    EXPECT_EQ(at(m_document, "/nested/1/1/0").path(), "/nested/1/1/0");
    EXPECT_EQ(at(m_document, "/objects/0/radius").path(), "/objects/0/radius");
    EXPECT_EQ(m_document.root().path(), "");
}

TEST_F(JsonDocumentPositions, LineTextHasNoLineBreak) {
    EXPECT_EQ(m_document.lineText(8), "    {\"type\": \"sphere\", \"radius\": -0.5}");
    EXPECT_EQ(m_document.lineText(11), "}");
    EXPECT_EQ(m_document.lineText(12), "");  // after the final newline
    EXPECT_EQ(m_document.lineText(13), "");
}

TEST(JsonDocument, NumbersAtTheEndOfTheInputHaveExactPositions) {
    // No look-ahead byte exists after the last number; the scan must not step back over a digit.
    const JsonDocument scalar = JsonDocument::fromString("  12345", "t.json");
    EXPECT_EQ(scalar.root().location(), (SourcePosition{1, 3}));
    const JsonDocument array = JsonDocument::fromString("[1,22]", "t.json");
    EXPECT_EQ(array.root().element(1).location(), (SourcePosition{1, 4}));
}

TEST(JsonDocument, ScalarsOfEveryKindHavePositions) {
    const JsonDocument document =
        JsonDocument::fromString("[null,true,false,\"s\",-1,18446744073709551615,2.5]", "t.json");
    const std::vector<int> columns = {2, 7, 12, 18, 22, 25, 46};
    ASSERT_EQ(document.root().size(), columns.size());
    for (std::size_t i = 0; i < columns.size(); ++i) {
        EXPECT_EQ(document.root().element(i).location(), (SourcePosition{1, columns[i]})) << "element " << i;
    }
}

TEST(JsonDocument, ByteOrderMarkIsNotCounted) {
    const JsonDocument document = JsonDocument::fromString("\xEF\xBB\xBF{\"a\": 1}", "t.json");
    EXPECT_EQ(document.root().location(), (SourcePosition{1, 1}));
    EXPECT_EQ(document.root().required("a").location(), (SourcePosition{1, 7}));
    EXPECT_EQ(document.lineText(1), "{\"a\": 1}");
}

TEST(JsonDocument, CrlfLineEndings) {
    const JsonDocument document = JsonDocument::fromString("{\r\n  \"a\": 1,\r\n  \"b\": 2\r\n}\r\n", "t.json");
    EXPECT_EQ(document.root().required("b").keyLocation(), (SourcePosition{3, 3}));
    EXPECT_EQ(document.root().required("b").location(), (SourcePosition{3, 8}));
    EXPECT_EQ(document.lineText(2), "  \"a\": 1,");
}

TEST(JsonDocument, PointerEscapesSlashAndTilde) {
    const JsonDocument document = JsonDocument::fromString(R"({"a/b": {"m~n": [0, 1]}})", "t.json");
    EXPECT_EQ(document.root().required("a/b").required("m~n").element(1).path(), "/a~1b/m~0n/1");
}

TEST(JsonDocument, KeepsTheParsedJson) {
    const JsonDocument document = JsonDocument::fromString(R"({"b": [1, {"c": null}], "a": "x"})", "t.json");
    EXPECT_EQ(document.json(), nlohmann::json::parse(R"({"a": "x", "b": [1, {"c": null}]})"));
    EXPECT_EQ(document.fileName(), "t.json");
}

TEST(JsonDocument, StaysValidWhenMoved) {
    JsonDocument first = JsonDocument::fromString(R"({"a": [1, 2]})", "t.json");
    const JsonDocument moved = std::move(first);
    EXPECT_EQ(moved.root().required("a").element(1).number(), 2.0);
    EXPECT_EQ(moved.root().required("a").element(1).location(), (SourcePosition{1, 11}));
}

// Writes random JSON with random whitespace and records where each value and key starts, so
// the positions the document reports can be checked against ones known by construction.
class RandomJsonWriter {
public:
    struct Expected {
        std::string pointer;
        std::size_t valueOffset;
        std::size_t keyOffset;
    };

    explicit RandomJsonWriter(std::uint32_t seed) : m_random(seed) {}

    std::string write() {
        whitespace();
        value("", 0, m_text.size());
        whitespace();
        return m_text;
    }
    const std::vector<Expected>& expected() const { return m_expected; }

private:
    std::uint32_t below(std::uint32_t n) { return m_random() % n; }

    void whitespace() {
        static const char* const kPieces[] = {"", " ", "  ", "\t", "\n", "\r\n", "\n    "};
        m_text += kPieces[below(7)];
    }

    void string() {
        static const char* const kPieces[] = {
            "a", "Z", "\\\"", "\\\\", "\\n", "\\u00e9", "\xC3\xA9", "\xE6\x97\xA5", "\xF0\x9F\x8E\xA5",
            " ", "/", "\\/",  "~"};
        m_text += '"';
        for (std::uint32_t i = below(6); i > 0; --i) m_text += kPieces[below(13)];
        m_text += '"';
    }

    void scalar() {
        static const char* const kNumbers[] = {"0",
                                               "-0",
                                               "7",
                                               "-12",
                                               "3.25",
                                               "-0.5e-3",
                                               "1E+9",
                                               "123456789012",
                                               "18446744073709551615",
                                               "-9223372036854775808",
                                               "2.5e300"};
        static const char* const kLiterals[] = {"true", "false", "null"};
        switch (below(3)) {
            case 0: m_text += kNumbers[below(11)]; break;
            case 1: m_text += kLiterals[below(3)]; break;
            default: string(); break;
        }
    }

    void value(const std::string& pointer, int depth, std::size_t keyOffset) {
        m_expected.push_back({pointer, m_text.size(), keyOffset});
        const std::uint32_t kind = depth >= 4 ? 2 : below(3);
        if (kind == 2) return scalar();
        const bool object = kind == 0;
        m_text += object ? '{' : '[';
        const std::uint32_t count = below(5);
        for (std::uint32_t i = 0; i < count; ++i) {
            if (i > 0) m_text += ',';
            whitespace();
            std::string child = pointer + "/" + std::to_string(i);
            const std::size_t childKey = m_text.size();
            if (object) {
                // Keys k0, k1, ... are unique; an escaped letter tests key unescaping too.
                m_text += i % 2 == 0 ? "\"k" + std::to_string(i) + "\"" : "\"\\u006b" + std::to_string(i) + "\"";
                child = pointer + "/k" + std::to_string(i);
                whitespace();
                m_text += ':';
                whitespace();
            }
            value(child, depth + 1, object ? childKey : m_text.size());
            whitespace();
        }
        m_text += object ? '}' : ']';
    }

    std::mt19937 m_random;
    std::string m_text;
    std::vector<Expected> m_expected;
};

// Line and column of a byte offset, counted the simple way: lines split at '\n', columns count
// bytes that do not continue a UTF-8 character.
SourcePosition expectedPosition(const std::string& text, std::size_t offset) {
    SourcePosition position;
    for (std::size_t i = 0; i < offset; ++i) {
        if (text[i] == '\n') {
            ++position.line;
            position.column = 1;
        } else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) {
            ++position.column;
        }
    }
    return position;
}

TEST(JsonDocument, RandomDocumentsLocateEveryValueAndKey) {
    std::size_t checked = 0;
    for (std::uint32_t seed = 1; seed <= 300; ++seed) {
        RandomJsonWriter writer(seed);
        const std::string text = writer.write();
        const JsonDocument document = JsonDocument::fromString(text, "random.json");
        ASSERT_EQ(document.json(), nlohmann::json::parse(text)) << text;
        for (const RandomJsonWriter::Expected& expected : writer.expected()) {
            const JsonNode node = at(document, expected.pointer);
            ASSERT_EQ(node.path(), expected.pointer);
            ASSERT_EQ(node.location(), expectedPosition(text, expected.valueOffset)) << expected.pointer << " in\n"
                                                                                     << text;
            ASSERT_EQ(node.keyLocation(), expectedPosition(text, expected.keyOffset)) << expected.pointer << " in\n"
                                                                                      << text;
            ++checked;
        }
    }
    EXPECT_GT(checked, 2000u);  // the writer really produced nested documents
}

TEST(JsonDocument, CorruptedDocumentsFailCleanly) {
    // Deleting, inserting or changing one byte, or cutting the text short, must give either a
    // document or a located SceneError: never a crash, another exception or a bogus place.
    static const char kInserts[] = {'{',  '}', '[', ']', ',', ':',  '"',    '\\',  '/',
                                    '\'', 'x', '0', '-', '.', '\n', '\xC3', '\xFF'};
    std::mt19937 random(7);
    int errors = 0;
    for (std::uint32_t seed = 1; seed <= 300; ++seed) {
        std::string text = RandomJsonWriter(seed).write();
        const std::size_t at = random() % (text.size() + 1);
        switch (random() % 4) {
            case 0: text.erase(std::min(at, text.size() - 1), 1); break;
            case 1: text.insert(text.begin() + std::ptrdiff_t(at), kInserts[random() % sizeof kInserts]); break;
            case 2: text[std::min(at, text.size() - 1)] = kInserts[random() % sizeof kInserts]; break;
            default: text.resize(at); break;
        }
        try {
            JsonDocument::fromString(text, "random.json");
        } catch (const SceneError& error) {
            ++errors;
            const auto lines = std::count(text.begin(), text.end(), '\n') + 1;
            EXPECT_GE(error.line(), 1) << text;
            EXPECT_LE(error.line(), lines) << text;
            EXPECT_GE(error.column(), 1) << text;
            EXPECT_EQ(std::string(error.what()).rfind("random.json:", 0), 0u) << error.what();
            EXPECT_FALSE(error.message().empty());
        }
    }
    EXPECT_GT(errors, 150);
}

// ---- Syntax errors ----

TEST(JsonDocument, SyntaxErrorFullText) {
    const SceneError error = parseError("{\n  \"a\": 1,\n}\n");
    EXPECT_STREQ(error.what(),
                 "t.json:2:9: error: trailing comma: JSON allows no ',' after the last member of an object\n"
                 "    2 |   \"a\": 1,\n"
                 "      |         ^");
    EXPECT_EQ(error.file(), "t.json");
    EXPECT_EQ(error.line(), 2);
    EXPECT_EQ(error.column(), 9);
    EXPECT_EQ(error.pointer(), "");
}

TEST(JsonDocument, TrailingCommaInArrayPointsAtTheComma) {
    const SceneError error = parseError("[1, 2, ]");
    EXPECT_EQ(error.column(), 6);
    EXPECT_EQ(error.message(), "trailing comma: JSON allows no ',' after the last element of an array");
}

TEST(JsonDocument, UnterminatedStringPointsAtItsOpeningQuote) {
    const SceneError line = parseError("{\n  \"mesh\": \"bunny.obj,\n  \"scale\": 2\n}");
    EXPECT_EQ(line.line(), 2);
    EXPECT_EQ(line.column(), 11);
    EXPECT_EQ(line.message(),
              "unterminated string: no closing quote before the end of the line "
              "(to put a line break inside a string, write \\n)");
    const SceneError file = parseError("{\"mesh\": \"bunny.obj");
    EXPECT_EQ(file.column(), 10);
    EXPECT_EQ(file.message(), "unterminated string: the file ends before its closing quote");
}

TEST(JsonDocument, TruncatedFileNamesTheUnclosedContainer) {
    const SceneError error = parseError("{\n  \"objects\": [\n    {\"mesh\": \"a.obj\"},\n    {\"mesh\": \"b.obj\"");
    EXPECT_EQ(error.line(), 4);
    EXPECT_EQ(error.column(), 21);  // just after the last character
    EXPECT_EQ(error.message(),
              "unexpected end of the file: the object opened at line 4, column 5 is not closed "
              "(is the file truncated?)");
}

TEST(JsonDocument, EmptyFileIsAnError) {
    for (const char* text : {"", "  \n\t\n", "\xEF\xBB\xBF"}) {
        const SceneError error = parseError(text);
        EXPECT_EQ(error.line(), 1);
        EXPECT_EQ(error.message(), "the file is empty; expected a JSON value (a scene is an object { ... })");
    }
}

TEST(JsonDocument, MissingCommaBetweenMembers) {
    const SceneError error = parseError("{\n  \"a\": 1\n  \"b\": 2\n}");
    EXPECT_EQ(error.line(), 3);
    EXPECT_EQ(error.column(), 3);
    EXPECT_EQ(error.message(),
              "expected ',' or '}' after the member, found a string \"b\" (is a ',' missing before it?)");
}

TEST(JsonDocument, MissingCommaBetweenElements) {
    const SceneError error = parseError("[1 2]");
    EXPECT_EQ(error.column(), 4);
    EXPECT_EQ(error.message(),
              "expected ',' or ']' after the element, found the number 2 (is a ',' missing before it?)");
}

TEST(JsonDocument, MismatchedBracketNamesTheOpenContainer) {
    const SceneError error = parseError("{\n  \"up\": [0, 1, 0},\n}");
    EXPECT_EQ(error.column(), 17);
    EXPECT_EQ(error.message(),
              "expected ',' or ']' after the element, found '}' (the array opened at line 2, "
              "column 9 is still open)");
    EXPECT_EQ(parseError(R"({"a": {"b": 1]})").message(),
              "expected ',' or '}' after the member, found ']' (the "
              "object opened at line 1, column 7 is still open)");
}

TEST(JsonDocument, MissingColon) {
    const SceneError error = parseError(R"({"a" 1})");
    EXPECT_EQ(error.column(), 6);
    EXPECT_EQ(error.message(), "expected ':' after the key, found the number 1");
}

TEST(JsonDocument, MissingValue) {
    EXPECT_EQ(parseError(R"({"a": })").message(), "expected a value, found '}'");
    EXPECT_EQ(parseError("[1,,2]").column(), 4);
}

TEST(JsonDocument, CommentsAreRejected) {
    const SceneError error = parseError("{\n  \"a\": 1, // the answer\n  \"b\": 2\n}");
    EXPECT_EQ(error.line(), 2);
    EXPECT_EQ(error.column(), 11);
    EXPECT_EQ(error.message(), "comments are not allowed in JSON");
    EXPECT_EQ(parseError("/* x */ {}").message(), "comments are not allowed in JSON");
}

TEST(JsonDocument, UnquotedKeysAndSingleQuotes) {
    const SceneError unquoted = parseError(R"({"a": 1, fov: 45})");
    EXPECT_EQ(unquoted.column(), 10);
    EXPECT_EQ(unquoted.message(), "object keys must be strings in double quotes: write \"fov\"");
    const SceneError single = parseError(R"({"a": 'x'})");
    EXPECT_EQ(single.column(), 7);
    EXPECT_EQ(single.message(), "strings must be in double quotes (\"...\"), not single quotes");
}

TEST(JsonDocument, BadWordsAreNamed) {
    EXPECT_EQ(parseError(R"({"a": True})").message(), "unknown word 'True'; JSON writes it in lower case: true");
    EXPECT_EQ(parseError("[NaN]").message(), "'NaN' is not a JSON number: JSON has no NaN or infinity");
    EXPECT_EQ(parseError("[-Infinity]").message(), "'-Infinity' is not a JSON number: JSON has no NaN or infinity");
    const SceneError partial = parseError(R"({"k": [1, {"x": tru}]})");
    EXPECT_EQ(partial.column(), 17);  // the start of the word, not the byte where the lexer gave up
    EXPECT_EQ(partial.message(),
              "expected a value (an object, array, string, number, true, false or null), found 'tru'");
}

TEST(JsonDocument, BadNumbersAndStrings) {
    const SceneError fraction = parseError("[1.x]");
    EXPECT_EQ(fraction.column(), 4);
    EXPECT_EQ(fraction.message(), "invalid number '1.': expected digit after '.'");
    EXPECT_EQ(parseError(R"({"a": 01})").message(), "numbers must not have leading zeros: 01");
    EXPECT_EQ(parseError("[.5]").message(), "a number needs a digit before its decimal point: write 0.5");
    const SceneError escape = parseError(R"({"a": "C:\path"})");
    EXPECT_EQ(escape.column(), 10);
    EXPECT_EQ(escape.message(),
              "invalid escape sequence '\\p' in a string; JSON allows \\\" \\\\ \\/ \\b \\f \\n \\r \\t "
              "and \\uXXXX");
    EXPECT_EQ(parseError("[\"\t\"]").message(),
              "raw control character U+0009 (HT) in a string; it must be escaped "
              "to \\u0009 or \\t");
    EXPECT_EQ(parseError("[\"caf\xE9\"]").message(),
              "invalid UTF-8 in a string (scene files must be saved as UTF-8, not e.g. Latin-1)");
}

TEST(JsonDocument, ContentAfterTheValue) {
    const SceneError error = parseError("{}\n{}");
    EXPECT_EQ(error.line(), 2);
    EXPECT_EQ(error.column(), 1);
    EXPECT_EQ(error.message(),
              "extra content after the end of the JSON value: found '{' (a file holds a single "
              "value; wrap several in an array or an object)");
    EXPECT_EQ(parseError("[1] x").column(), 5);
}

TEST(JsonDocument, DuplicateKeyNamesBothPlaces) {
    const SceneError error = parseError("{\n  \"camera\": {\n    \"fov\": 40,\n    \"fov\": 50\n  }\n}");
    EXPECT_EQ(error.line(), 4);
    EXPECT_EQ(error.column(), 5);
    EXPECT_EQ(error.pointer(), "/camera/fov");
    EXPECT_EQ(error.message(), "duplicate key \"fov\": the object already has it at line 3, column 5");
    // The same key written with an escape is the same key.
    EXPECT_EQ(parseError(R"({"ab": 1, "a\u0062": 2})").column(), 11);
}

TEST(JsonDocument, EqualKeysInDifferentObjectsAreFine) {
    const JsonDocument document = JsonDocument::fromString(R"([{"a": 1}, {"a": 2}, {"b": {"a": 3}}])", "t.json");
    EXPECT_EQ(document.root().element(1).required("a").number(), 2.0);
}

TEST(JsonDocument, NumberOverflowIsRejected) {
    const SceneError error = parseError(R"({"scale": [1, -1e400]})");
    EXPECT_EQ(error.column(), 15);
    EXPECT_EQ(error.message(), "the number -1e400 is too large: numbers must lie within about ±1.8e308");
    EXPECT_EQ(parseError("1e400").column(), 1);
}

TEST(JsonDocument, NulBytesAndUtf16AreRejected) {
    const SceneError nul = parseError(std::string("{\"a\": 1}\0{", 10));
    EXPECT_EQ(nul.column(), 9);
    EXPECT_EQ(nul.message(), "unexpected NUL byte (is this a binary file?)");
    EXPECT_EQ(parseError(std::string("\xFF\xFE{\0}\0", 6)).message(),
              "the file is UTF-16 encoded; scene files must be UTF-8");
}

TEST(JsonDocument, NestingDepthIsLimited) {
    const std::size_t limit = JsonDocument::kMaxDepth;
    const JsonDocument deepest = JsonDocument::fromString(std::string(limit, '[') + std::string(limit, ']'), "t.json");
    EXPECT_TRUE(deepest.root().isArray());
    const SceneError error = parseError(std::string(limit + 1, '[') + std::string(limit + 1, ']'));
    EXPECT_EQ(error.column(), int(limit) + 1);
    EXPECT_EQ(error.message(), "objects and arrays nest deeper than 256 levels");
}

// ---- Files ----

TEST(JsonDocument, ReadsAFileAndKeepsItsNameAsGiven) {
    const std::string path = dataPath("shot.json");
    const JsonDocument document = JsonDocument::fromFile(path);
    EXPECT_EQ(document.fileName(), path);
    EXPECT_EQ(document.root().required("objects").size(), 3u);
}

TEST(JsonDocument, MissingFileNamesThePathAndTheReason) {
    const std::string path = "/nonexistent-versor-dir/scenes/missing.json";
    try {
        JsonDocument::fromFile(path);
        FAIL() << "no error";
    } catch (const IoError& error) {
        EXPECT_EQ(std::string(error.what()), path + ": cannot read the scene file: No such file or directory");
    }
}

TEST(JsonDocument, DirectoryIsNotAFile) {
    const std::string path = dataPath("");
    try {
        JsonDocument::fromFile(path);
        FAIL() << "no error";
    } catch (const IoError& error) {
        EXPECT_EQ(std::string(error.what()), path + ": cannot read the scene file: not a regular file (a directory)");
    }
}

// /dev/zero would be read until memory runs out; a FIFO would block the open forever.
TEST(JsonDocument, DeviceOrFifoIsRefusedBeforeReading) {
    try {
        JsonDocument::fromFile("/dev/zero");
        FAIL() << "no error";
    } catch (const IoError& error) {
        EXPECT_EQ(std::string(error.what()),
                  "/dev/zero: cannot read the scene file: not a regular file (a character device)");
    }
}

}  // namespace
}  // namespace versor
