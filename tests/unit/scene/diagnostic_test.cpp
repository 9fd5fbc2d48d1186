// Diagnostic::format: the compiler-style text shared by scene errors and warnings; SceneError.
#include "renderer/core/diagnostic.h"

#include "renderer/scene/scene_error.h"

#include <gtest/gtest.h>

#include <string>

namespace versor {
namespace {

TEST(Diagnostic, FormatsEveryPart) {
    const Diagnostic diagnostic{Severity::Error,
                                "scenes/shot.json",
                                12,
                                20,
                                "/objects/2/orientation",
                                "bad",
                                "    \"orientation\": [0, 0, 1],"};
    EXPECT_EQ(diagnostic.format(),
              "scenes/shot.json:12:20: error: /objects/2/orientation: bad\n"
              "   12 |     \"orientation\": [0, 0, 1],\n"
              "      |                    ^");
}

TEST(Diagnostic, LeavesOutMissingParts) {
    EXPECT_EQ((Diagnostic{Severity::Warning, "", 0, 0, "", "no samples", ""}).format(), "warning: no samples");
    EXPECT_EQ((Diagnostic{Severity::Error, "a.json", 0, 0, "", "unreadable", ""}).format(),
              "a.json: error: unreadable");
    EXPECT_EQ((Diagnostic{Severity::Error, "a.json", 3, 0, "/x", "m", ""}).format(), "a.json:3: error: /x: m");
    EXPECT_EQ((Diagnostic{Severity::Error, "a.json", 3, 2, "", "m", ""}).format(), "a.json:3:2: error: m");
}

TEST(Diagnostic, CaretLinesUpAfterTabsAndMultiByteCharacters) {
    // Column 5 is the 'x': tab, 'é' (2 bytes), '日' (3 bytes) and a space come before it.
    const Diagnostic diagnostic{Severity::Error, "t.json", 1, 5, "", "m", "\té日 x"};
    EXPECT_EQ(diagnostic.format(),
              "t.json:1:5: error: m\n"
              "    1 | \té日 x\n"
              "      | \t   ^");
}

TEST(Diagnostic, CaretMayFollowTheLastCharacter) {
    const Diagnostic diagnostic{Severity::Error, "t.json", 2, 4, "", "m", "[1,"};
    EXPECT_EQ(diagnostic.format(), "t.json:2:4: error: m\n    2 | [1,\n      |    ^");
}

TEST(Diagnostic, LongLinesShowAWindowAroundTheCaret) {
    const std::string line = std::string(200, 'a') + "X" + std::string(200, 'b');
    const Diagnostic diagnostic{Severity::Error, "t.json", 1, 201, "", "m", line};
    const std::string expected = "t.json:1:201: error: m\n    1 | ..." + std::string(40, 'a') + "X" +
                                 std::string(59, 'b') + "...\n      | " + std::string(43, ' ') + "^";
    EXPECT_EQ(diagnostic.format(), expected);
}

TEST(Diagnostic, WideLineNumbersKeepTheBarsAligned) {
    const Diagnostic diagnostic{Severity::Error, "t.json", 1234567, 1, "", "m", "x"};
    EXPECT_EQ(diagnostic.format(), "t.json:1234567:1: error: m\n1234567 | x\n        | ^");
}

TEST(SceneError, IsAVersorErrorThatKeepsItsParts) {
    const Diagnostic diagnostic{Severity::Warning, "s.json", 4, 2, "/a/0", "bad value", " [1]"};
    try {
        throw SceneError(diagnostic);
    } catch (const Error& error) {
        const auto& scene = dynamic_cast<const SceneError&>(error);
        EXPECT_STREQ(error.what(), "s.json:4:2: error: /a/0: bad value\n    4 |  [1]\n      |  ^");
        EXPECT_EQ(scene.diagnostic().severity, Severity::Error);  // whatever it was built from
        EXPECT_EQ(scene.file(), "s.json");
        EXPECT_EQ(scene.line(), 4);
        EXPECT_EQ(scene.column(), 2);
        EXPECT_EQ(scene.pointer(), "/a/0");
        EXPECT_EQ(scene.message(), "bad value");
    }
}

}  // namespace
}  // namespace versor
