// JsonNode: typed reads that state what they expected and what they found, required and unknown
// keys with suggestions, iteration in document order, the loader's own errors and warnings.
#include "renderer/scene/json_node.h"

#include "renderer/core/warnings.h"
#include "tests/unit/scene/scene_test_support.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace versor {
namespace {

using test::dataPath;
using test::sceneErrorOf;

JsonDocument parse(std::string text) { return JsonDocument::fromString(std::move(text), "t.json"); }

TEST(JsonNode, TypeMismatchFullMessage) {
    const std::string path = dataPath("shot.json");
    const JsonDocument document = JsonDocument::fromFile(path);
    const JsonNode orientation = document.root().required("objects").element(2).required("orientation");
    const SceneError error = sceneErrorOf([&] { orientation.numbers4("a quaternion [x, y, z, w] of 4 numbers"); });
    EXPECT_EQ(std::string(error.what()),
              path +
                  ":8:22: error: /objects/2/orientation: expected a quaternion [x, y, z, w] of 4 numbers, "
                  "found an array of 3\n"
                  "    8 |       \"orientation\": [0, 0, 1],\n"
                  "      |                      ^");
    EXPECT_EQ(error.file(), path);
    EXPECT_EQ(error.line(), 8);
    EXPECT_EQ(error.column(), 22);
    EXPECT_EQ(error.pointer(), "/objects/2/orientation");
    EXPECT_EQ(error.message(), "expected a quaternion [x, y, z, w] of 4 numbers, found an array of 3");
}

TEST(JsonNode, DescribesValuesInWords) {
    const JsonDocument document = parse(R"([null, true, false, 3.50, 1e3, -7, "say \"hi\"\n", [], [1], {}, {"a": 1},
        "a string far longer than forty bytes, which gets cut"])");
    const std::vector<std::string> expected = {"null",
                                               "true",
                                               "false",
                                               "the number 3.50",
                                               "the number 1e3",
                                               "the number -7",
                                               "a string \"say \\\"hi\\\"\\n\"",
                                               "an empty array",
                                               "an array of 1",
                                               "an empty object",
                                               "an object",
                                               "a string \"a string far longer than forty bytes, wh...\""};
    ASSERT_EQ(document.root().size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(document.root().element(i).describe(), expected[i]);
}

TEST(JsonNode, EveryReadRejectsEveryWrongKind) {
    const JsonDocument document =
        parse(R"({"null": null, "bool": true, "number": 3.5, "string": "abc", "array": [1, 2], "object": {"a": 1}})");
    struct Read {
        std::string expected;
        std::vector<JsonKind> accepted;
        std::function<void(const JsonNode&)> read;
    };
    const std::vector<Read> reads = {
        {"a number", {JsonKind::Number}, [](const JsonNode& n) { n.number(); }},
        {"a positive number", {JsonKind::Number}, [](const JsonNode& n) { n.positiveNumber(); }},
        {"an integer", {}, [](const JsonNode& n) { n.integer(); }},
        {"a string", {JsonKind::String}, [](const JsonNode& n) { n.string(); }},
        {"true or false", {JsonKind::Boolean}, [](const JsonNode& n) { n.boolean(); }},
        {"an array of 3 numbers [x, y, z]", {}, [](const JsonNode& n) { n.vec3(); }},
        {"an array of 2 numbers [x, y]", {JsonKind::Array}, [](const JsonNode& n) { n.vec2(); }},
        {"one of \"x\", \"y\"",
         {},
         [](const JsonNode& n) {
             n.oneOf({"x", "y"});
         }},
        {"an array", {JsonKind::Array}, [](const JsonNode& n) { n.elements(); }},
        {"an array", {JsonKind::Array}, [](const JsonNode& n) { n.element(0); }},
        {"an object", {JsonKind::Object}, [](const JsonNode& n) { n.members(); }},
        {"an object", {JsonKind::Object}, [](const JsonNode& n) { n.required("a"); }},
        {"an object", {JsonKind::Object}, [](const JsonNode& n) { n.optional("a"); }},
        {"an object", {JsonKind::Object}, [](const JsonNode& n) { n.has("a"); }},
        {"an object", {JsonKind::Object}, [](const JsonNode& n) { n.allowKeys({"a"}); }},
    };
    for (const Read& read : reads) {
        for (const JsonNode value : document.root().members()) {
            const bool accepted =
                std::find(read.accepted.begin(), read.accepted.end(), value.kind()) != read.accepted.end();
            if (accepted) {
                EXPECT_NO_THROW(read.read(value)) << read.expected << " on " << value.path();
                continue;
            }
            const SceneError error = sceneErrorOf([&] { read.read(value); });
            EXPECT_EQ(error.message(), fmt::format("expected {}, found {}", read.expected, value.describe()))
                << value.path();
            EXPECT_EQ(error.pointer(), value.path());
            EXPECT_EQ(error.column(), value.location().column);
        }
    }
}

TEST(JsonNode, MissingRequiredFieldPointsAtTheObject) {
    const JsonDocument document = parse("{\"camera\": {\"up\": [0, 1, 0]}}");
    const SceneError error = sceneErrorOf([&] { document.root().required("camera").required("fov"); });
    EXPECT_EQ(error.message(), "missing required field \"fov\"");
    EXPECT_EQ(error.pointer(), "/camera");
    EXPECT_EQ(error.column(), 12);
}

TEST(JsonNode, MissingRequiredFieldNamesAMisspeltKey) {
    const JsonDocument document = parse("{\"camera\": {\"postion\": [0, 0, 5], \"up\": [0, 1, 0]}}");
    const SceneError error = sceneErrorOf([&] { document.root().required("camera").required("position"); });
    EXPECT_EQ(error.message(), "missing required field \"position\" (is \"postion\" a misspelling of it?)");
}

TEST(JsonNode, OptionalAndHas) {
    const JsonDocument document = parse(R"({"fov": 40, "none": null})");
    EXPECT_EQ(document.root().optional("fov")->number(), 40.0);
    EXPECT_FALSE(document.root().optional("focus").has_value());
    EXPECT_TRUE(document.root().has("none"));
    EXPECT_TRUE(document.root().optional("none")->isNull());
    EXPECT_FALSE(document.root().has("fo"));
}

TEST(JsonNode, UnknownKeySuggestsTheNearest) {
    const JsonDocument document = parse("{\"camera\": {\"up\": [0, 1, 0], \"postion\": [0, 0, 5]}}");
    const JsonNode camera = document.root().required("camera");
    const SceneError error = sceneErrorOf([&] { camera.allowKeys({"position", "look_at", "up", "fov"}); });
    EXPECT_EQ(error.message(), "unknown key \"postion\"; did you mean \"position\"?");
    EXPECT_EQ(error.pointer(), "/camera/postion");
    EXPECT_EQ(error.line(), 1);
    EXPECT_EQ(error.column(), 30);  // the key, not its value
}

TEST(JsonNode, UnknownKeyWithoutACloseOneListsTheValidKeys) {
    const JsonDocument document = parse(R"({"camera": {"colour": [1, 0, 0]}})");
    const SceneError error = sceneErrorOf([&] {
        document.root().required("camera").allowKeys({"position", "look_at", "up", "fov"});
    });
    EXPECT_EQ(error.message(), "unknown key \"colour\"; valid keys are \"position\", \"look_at\", \"up\", \"fov\"");
    EXPECT_EQ(error.column(), 13);
    const SceneError none = sceneErrorOf([&] { document.root().required("camera").allowKeys({}); });
    EXPECT_EQ(none.message(), "unknown key \"colour\"; this object takes no keys");
}

TEST(JsonNode, AllowKeysReportsTheFirstUnknownKeyInDocumentOrder) {
    const JsonDocument document = parse(R"({"up": 1, "zz": 2, "aa": 3})");
    const SceneError error = sceneErrorOf([&] { document.root().allowKeys({"up"}); });
    EXPECT_EQ(error.pointer(), "/zz");
    EXPECT_NO_THROW(document.root().allowKeys({"aa", "up", "zz", "extra"}));
}

TEST(JsonNode, EnumerationReturnsTheMatchingValue) {
    enum class Shape { Mesh, Sphere };
    const JsonDocument document = parse(R"(["sphere", "mesh"])");
    EXPECT_EQ(document.root().element(0).enumeration<Shape>({{"mesh", Shape::Mesh}, {"sphere", Shape::Sphere}}),
              Shape::Sphere);
    EXPECT_EQ(document.root().element(1).oneOf({"sphere", "mesh"}), 1u);
}

TEST(JsonNode, EnumerationSuggestsTheNearestValue) {
    enum class Shape { Mesh, Sphere };
    const JsonDocument document = parse(R"({"type": "shpere", "light": "laser"})");
    const SceneError typo = sceneErrorOf([&] {
        document.root().required("type").enumeration<Shape>({{"mesh", Shape::Mesh}, {"sphere", Shape::Sphere}});
    });
    EXPECT_EQ(typo.message(),
              "expected one of \"mesh\", \"sphere\", found a string \"shpere\"; did you mean \"sphere\"?");
    EXPECT_EQ(typo.column(), 10);
    const SceneError far = sceneErrorOf([&] { document.root().required("light").oneOf({"point", "area", "sun"}); });
    EXPECT_EQ(far.message(), "expected one of \"point\", \"area\", \"sun\", found a string \"laser\"");
}

TEST(JsonNode, IntegerRangeChecks) {
    const JsonDocument document = parse(R"({"spp": 0, "big": 3000000000, "neg": -1, "huge": 1e30,
        "max": 18446744073709551615, "min": -9223372036854775808})");
    const JsonNode root = document.root();
    EXPECT_EQ(sceneErrorOf([&] { root.required("spp").integer(1, 4096); }).message(),
              "expected an integer from 1 to 4096, found the number 0");
    EXPECT_EQ(sceneErrorOf([&] { root.required("spp").integer(1); }).message(),
              "expected a positive integer, found the number 0");
    EXPECT_EQ(sceneErrorOf([&] { root.required("big").integer(); }).message(),
              "expected an integer of at most 2147483647, found the number 3000000000");
    EXPECT_EQ(sceneErrorOf([&] { root.required("neg").integer<std::uint32_t>(); }).message(),
              "expected a non-negative integer, found the number -1");
    EXPECT_EQ(sceneErrorOf([&] { root.required("huge").integer<std::uint32_t>(); }).message(),
              "expected an integer from 0 to 4294967295, found the number 1e30");
    EXPECT_EQ(sceneErrorOf([&] { root.required("neg").integer<std::uint64_t>(); }).message(),
              "expected a non-negative integer, found the number -1");
    EXPECT_EQ(sceneErrorOf([&] { root.required("huge").integer<std::int64_t>(); }).message(),
              "expected an integer of at most 9223372036854775807, found the number 1e30");
    EXPECT_EQ(sceneErrorOf([&] { root.required("max").integer<std::int64_t>(); }).message(),
              "expected an integer of at most 9223372036854775807, found the number 18446744073709551615");
    EXPECT_EQ(root.required("big").integer<std::int64_t>(), 3000000000);
    EXPECT_EQ(root.required("max").integer<std::uint64_t>(), 18446744073709551615u);
    EXPECT_EQ(root.required("min").integer<std::int64_t>(), std::numeric_limits<std::int64_t>::min());
    EXPECT_EQ(root.required("neg").integer(-1, 1), -1);
}

TEST(JsonNode, IntegerAcceptsIntegralValuesWrittenWithFractionOrExponent) {
    const JsonDocument document = parse(R"([16.0, 1e3, 2.5, -0.0])");
    EXPECT_EQ(document.root().element(0).integer(), 16);
    EXPECT_EQ(document.root().element(1).integer<std::uint16_t>(), 1000);
    EXPECT_EQ(sceneErrorOf([&] { document.root().element(2).integer(); }).message(),
              "expected an integer, found the number 2.5");
    EXPECT_EQ(document.root().element(3).integer<unsigned>(), 0u);
}

TEST(JsonNode, NumberRangeChecks) {
    const JsonDocument document = parse(R"({"neg": -1, "zero": 0, "frac": 1.5, "big": 1e39})");
    const JsonNode root = document.root();
    EXPECT_EQ(sceneErrorOf([&] { root.required("neg").positiveNumber(); }).message(),
              "expected a positive number, found the number -1");
    EXPECT_EQ(sceneErrorOf([&] { root.required("zero").positiveNumber(); }).message(),
              "expected a positive number, found the number 0");
    EXPECT_EQ(sceneErrorOf([&] { root.required("neg").nonNegativeNumber(); }).message(),
              "expected a non-negative number, found the number -1");
    EXPECT_EQ(root.required("zero").nonNegativeNumber(), 0.0);
    EXPECT_EQ(sceneErrorOf([&] { root.required("frac").number(0, 1); }).message(),
              "expected a number from 0 to 1, found the number 1.5");
    EXPECT_EQ(root.required("frac").number(1.5, 2), 1.5);
    EXPECT_EQ(root.required("big").number(), 1e39);
    EXPECT_EQ(sceneErrorOf([&] { root.required("big").floatNumber(); }).message(),
              "expected a number within single-precision range (about ±3.4e38), found the number 1e39");
    EXPECT_EQ(root.required("frac").floatNumber(), 1.5f);
}

TEST(JsonNode, FixedSizeNumberArrays) {
    const JsonDocument document = parse(R"({"p": [1, 2, 3.5], "short": [1, 2], "bad": [1, "2", 3]})");
    const JsonNode root = document.root();
    EXPECT_EQ(root.required("p").vec3(), Vec3(1, 2, 3.5));
    EXPECT_EQ(root.required("short").vec2(), Vec2(1, 2));
    EXPECT_EQ(sceneErrorOf([&] { root.required("short").vec3(); }).message(),
              "expected an array of 3 numbers [x, y, z], found an array of 2");
    EXPECT_EQ(sceneErrorOf([&] { root.required("p").numbers<4>("a colour [r, g, b, a]"); }).message(),
              "expected a colour [r, g, b, a], found an array of 3");
    const SceneError element = sceneErrorOf([&] { root.required("bad").vec3(); });
    EXPECT_EQ(element.message(), "expected a number, found a string \"2\"");
    EXPECT_EQ(element.pointer(), "/bad/1");
    EXPECT_EQ(element.column(), 48);
}

TEST(JsonNode, ElementOutOfRange) {
    const JsonDocument document = parse("[1, 2, 3]");
    EXPECT_EQ(document.root().element(2).number(), 3.0);
    EXPECT_EQ(sceneErrorOf([&] { document.root().element(3); }).message(),
              "expected an array of at least 4 elements, found an array of 3");
}

TEST(JsonNode, IteratesInDocumentOrder) {
    const JsonDocument document = JsonDocument::fromFile(dataPath("positions.json"));
    std::vector<std::string> keys;
    for (const JsonNode member : document.root().members()) keys.emplace_back(*member.key());
    EXPECT_EQ(keys, (std::vector<std::string>{"name", "next", "ünïcode", "after", "back\\", "nested", "tabbed",
                                              "objects", "empty"}));
    std::vector<std::string> paths;
    for (const JsonNode element : document.root().required("nested").element(1).elements())
        paths.push_back(element.path());
    EXPECT_EQ(paths, (std::vector<std::string>{"/nested/1/0", "/nested/1/1"}));
    EXPECT_TRUE(document.root().required("empty").members().empty());
}

TEST(JsonNode, RangesWorkWithStandardAlgorithms) {
    static_assert(std::forward_iterator<JsonNode::Range::Iterator>);
    const JsonDocument document = parse(R"([1, "two", 3, "four"])");
    const JsonNode::Range elements = document.root().elements();
    EXPECT_EQ(std::ranges::count_if(elements, [](const JsonNode& n) { return n.isString(); }), 2);
    const auto three =
        std::ranges::find_if(elements, [](const JsonNode& n) { return n.isNumber() && n.number() == 3; });
    EXPECT_EQ((*three).path(), "/2");
    EXPECT_EQ(std::vector<JsonNode>(elements.begin(), elements.end()).size(), 4u);
}

TEST(JsonNode, LoaderErrorsAtValueAndKey) {
    const JsonDocument document = parse(R"({"objects": [{"material": "flor"}]})");
    const JsonNode material = document.root().required("objects").element(0).required("material");
    const SceneError error = material.error("material \"flor\" does not exist; did you mean \"floor\"?");
    EXPECT_STREQ(error.what(),
                 "t.json:1:27: error: /objects/0/material: material \"flor\" does not exist; did you "
                 "mean \"floor\"?\n"
                 "    1 | {\"objects\": [{\"material\": \"flor\"}]}\n"
                 "      |                           ^");
    EXPECT_EQ(material.keyError("conflicts with \"bsdf\"").column(), 15);
    EXPECT_EQ(material.key(), "material");
    EXPECT_FALSE(document.root().required("objects").element(0).key().has_value());
}

TEST(JsonNode, WarningsGoToTheSinkWithTheirPlace) {
    CollectingWarningSink sink;
    const ScopedWarningSink installed(sink);
    const JsonDocument document = parse("{\n  \"orientation\": [0, 0, 0, 2]\n}");
    document.root().required("orientation").warn("quaternion of length 2 normalized");
    ASSERT_EQ(sink.texts().size(), 1u);
    EXPECT_EQ(sink.texts()[0],
              "t.json:2:18: warning: /orientation: quaternion of length 2 normalized\n"
              "    2 |   \"orientation\": [0, 0, 0, 2]\n"
              "      |                  ^");
    EXPECT_EQ(sink.warnings()[0].severity, Severity::Warning);
    EXPECT_EQ(sink.warnings()[0].path, "/orientation");
}

}  // namespace
}  // namespace versor
