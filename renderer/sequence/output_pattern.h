// Output path patterns: where each frame of a sequence is written, e.g. "renders/shot.####.exr"
// (frame 7 -> renders/shot.0007.exr). Rules:
//
// - A run of N '#' is the frame number, zero-padded to N characters; "%d" (no padding) and
//   "%0Nd" (padded to N, N from 1 to kMaxFramePlaceholderWidth) are the printf spellings of the
//   same thing, and "%%" is a literal '%'. Any other '%' sequence is an error, as is a second
//   placeholder.
// - Padding follows printf's %0Nd exactly, minus sign included: the sign takes one of the N
//   characters (frame -7 with "####" -> "-007", -1234 -> "-1234"), and a number wider than N is
//   written whole, never truncated (12345 -> "12345"). So "####" and "%04d" name the same files.
// - Placeholders and "%%" are recognised only in the file name, the part after the last '/'.
//   The folder part is used exactly as written: a folder the user does not control ("C#",
//   "100%") keeps its meaning, no '#' needs an escape that does not exist, and every frame of a
//   sequence lands in one folder (which --resume and leftover listing rely on). A per-frame
//   folder ("renders/####/beauty.exr") is therefore not a pattern: that "####" is literal.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace versor {

/// The widest padding a placeholder may ask for ("#" x 32 or "%032d"); a 32-bit frame number
/// has at most 11 characters, so anything wider is a typo.
inline constexpr int kMaxFramePlaceholderWidth = 32;

/// A validated output path pattern (rules in the file comment).
class OutputPattern {
public:
    /// Validates `text`. `origin` names its source in messages ("--output", "scene.json:
    /// /output/path"). Throws SequenceError, quoting the text with a caret at the offence, for an
    /// empty text, a text without a file name (ending in '/', or "." or ".."), a NUL character,
    /// a '%' not followed by "d", "0Nd" or "%", a width beyond kMaxFramePlaceholderWidth, or
    /// more than one frame placeholder.
    static OutputPattern parse(std::string text, std::string_view origin = "output pattern");

    /// The pattern as given.
    const std::string& text() const { return m_text; }

    /// Whether the file name holds a frame placeholder; without one every frame gets the same
    /// path (see withDefaultFramePlaceholder()).
    bool hasFramePlaceholder() const { return m_width > 0; }

    /// The minimum number of characters of the frame number (0 without a placeholder).
    int frameWidth() const { return m_width; }

    /// The path of `frame`: the placeholder replaced by the padded number, "%%" by '%'.
    std::string framePath(std::int32_t frame) const;

    /// The folder part exactly as written, without the last '/' ("renders" for
    /// "renders/shot.####.exr", "/" for "/shot.exr", empty for a bare file name).
    std::filesystem::path folder() const;

    /// Whether `fileName` (no folder) is the file name framePath() gives for some 32-bit frame.
    /// Exact: with "####", "shot.0007.exr" and "shot.12345.exr" match, "shot.007.exr" and
    /// "shot.00012345.exr" do not.
    bool matchesFileName(std::string_view fileName) const;

private:
    OutputPattern() = default;

    std::string m_text;
    std::string m_folder;  // up to and including the last '/', empty for a bare file name
    std::string m_prefix;  // file name before the placeholder, "%%" already unescaped
    std::string m_suffix;  // file name after the placeholder (the whole name without one)
    int m_width = 0;       // 0: no placeholder
};

/// `pattern` (validated as by OutputPattern::parse) if it has a frame placeholder; otherwise the
/// same path with ".#...#" (`digits` hashes) inserted before the file name's extension, so that a
/// multi-frame render never writes every frame over one file: "renders/shot.exr" ->
/// "renders/shot.####.exr", "shot" -> "shot.####", ".hidden" -> ".hidden.####". Throws
/// SequenceError for an invalid pattern and Error for `digits` outside 1 to
/// kMaxFramePlaceholderWidth.
std::string withDefaultFramePlaceholder(std::string_view pattern, int digits = 4,
                                        std::string_view origin = "output pattern");

}  // namespace versor
