// The error of the frame-sequence helpers: a frame list or an output pattern the user typed that
// cannot be used. The text is usually one command-line argument, so the message quotes it whole
// and, like the scene loader's diagnostics, shows it again with a caret under the offending
// character:
//
//     --frames "1-20x0": a step must be a positive integer, found "0" at column 6
//         1-20x0
//              ^
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "renderer/core/error.h"

namespace versor {

/// A frame list or output pattern that cannot be used, with the place in it.
class SequenceError : public Error {
public:
    /// `origin` names where `text` came from ("--frames", "output pattern"); `column` is the
    /// 1-based character (UTF-8 code point) the caret points at, one past the end for "found
    /// nothing", or 0 for an error that has no place in the text. `reason` says what was expected
    /// and what was found, in plain words; it carries its own "at column N" where that reads
    /// well, since the column is shown by the caret only. The message is `origin "text": reason`
    /// and the caret excerpt; with an empty text and no column (a check of parsed values without
    /// their text) it is just `origin: reason`.
    SequenceError(std::string origin, std::string text, std::size_t column, std::string reason);

    /// Where the text came from, e.g. "--frames".
    const std::string& origin() const { return m_origin; }
    /// The whole text, as given.
    const std::string& text() const { return m_text; }
    /// 1-based column of the offending character, 0 when there is none.
    std::size_t column() const { return m_column; }
    /// The message without the origin, the quoted text and the caret excerpt.
    const std::string& reason() const { return m_reason; }

private:
    std::string m_origin;
    std::string m_text;
    std::size_t m_column;
    std::string m_reason;
};

/// `text` in double quotes, with '"', '\' and control characters escaped (\n, \t, \xNN), for
/// quoting user input inside a message on one line.
std::string quoted(std::string_view text);

/// The 1-based column (counted in UTF-8 code points, as SequenceError expects) of the character
/// that starts at byte `offset` of `text`; text.size() gives the column one past the end.
std::size_t columnAt(std::string_view text, std::size_t offset);

}  // namespace versor
