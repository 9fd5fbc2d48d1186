// The part of a user's text shown under an error message with a caret under the offending
// character: the whole text, or a window around the caret when it is long (a minified one-line
// scene, a generated frame list of thousands of entries), so the caret line never wraps out of
// place. Diagnostics (diagnostic.h) and command-line value errors (sequence_error.h) lay it out
// each in their own way.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace versor {

/// Texts longer than this many characters are shown as a window of this size.
inline constexpr std::size_t kMaxExcerptCharacters = 100;
/// How many characters of a window come before the caret.
inline constexpr std::size_t kExcerptContextBeforeCaret = 40;

struct CaretExcerpt {
    /// The text or its window, with "..." where text was cut off at either end.
    std::string shown;
    /// What goes before the caret on the line under `shown`: blanks, except that tabs before the
    /// caret are kept as tabs so the caret lines up whatever the terminal's tab width.
    std::string pad;
};

/// The excerpt of `text` with the caret under 1-based character `column` (UTF-8 code points;
/// 0 means the first). The caret may sit one past the last character (an error at the end).
CaretExcerpt caretExcerpt(std::string_view text, std::size_t column);

/// Whether `c` is a UTF-8 continuation byte (not the start of a character).
inline bool isUtf8ContinuationByte(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

}  // namespace versor
