#include "renderer/sequence/output_pattern.h"

#include <charconv>

#include <fmt/format.h>

#include "renderer/core/error.h"
#include "renderer/sequence/sequence_error.h"

namespace versor {

namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }

// Characters printf allows between '%' and the conversion: flags, width, precision, length.
bool isPrintfModifier(char c) {
    return isDigit(c) || std::string_view("-+ #.'hlLjzt").find(c) != std::string_view::npos;
}

// Scans the file name of a pattern, collecting the literal text around the one placeholder.
class PatternScanner {
public:
    PatternScanner(std::string_view text, std::string_view origin) : m_text(text), m_origin(origin) {}

    [[noreturn]] void fail(std::size_t offset, const std::string& reason) const {
        throw SequenceError(std::string(m_origin), std::string(m_text), columnAt(m_text, offset), reason);
    }

    std::size_t column(std::size_t offset) const { return columnAt(m_text, offset); }

    // Scans m_text[begin, end) and fills prefix, suffix and width.
    void scanFileName(std::size_t begin) {
        std::size_t i = begin;
        while (i < m_text.size()) {
            const char c = m_text[i];
            if (c == '#') {
                std::size_t j = i;
                while (j < m_text.size() && m_text[j] == '#') ++j;
                if (j - i > std::size_t(kMaxFramePlaceholderWidth))
                    fail(i, fmt::format("a run of {} \"#\" at column {} asks for more than the {} digits allowed",
                                        j - i, column(i), kMaxFramePlaceholderWidth));
                placeholder(i, j, int(j - i));
                i = j;
            } else if (c == '%') {
                i = scanPercent(i);
            } else {
                literal(c);
                ++i;
            }
        }
    }

    std::string prefix, suffix;
    int width = 0;

private:
    // Handles the '%' sequence at `at` and returns the offset after it.
    std::size_t scanPercent(std::size_t at) {
        const std::string_view rest = m_text.substr(at);
        if (rest.starts_with("%%")) {
            literal('%');
            return at + 2;
        }
        if (rest.starts_with("%d")) {
            placeholder(at, at + 2, 1);
            return at + 2;
        }
        // "%0Nd": N without leading zeros, so "%004d" is not silently read as width 4.
        std::size_t j = at + 2;
        while (j < m_text.size() && isDigit(m_text[j])) ++j;
        if (rest.starts_with("%0") && j > at + 2 && m_text[at + 2] != '0' && j < m_text.size() && m_text[j] == 'd') {
            int value = 0;
            const auto [end, error] = std::from_chars(m_text.data() + at + 2, m_text.data() + j, value);
            if (error != std::errc() || value > kMaxFramePlaceholderWidth)
                fail(at, fmt::format("the width of {} at column {} must be from 1 to {}, found {}",
                                     quoted(m_text.substr(at, j + 1 - at)), column(at), kMaxFramePlaceholderWidth,
                                     m_text.substr(at + 2, j - at - 2)));
            placeholder(at, j + 1, value);
            return j + 1;
        }
        // Not ours: quote the whole printf-like sequence ("%5d", "%s", "%-04d").
        std::size_t end = at + 1;
        while (end < m_text.size() && isPrintfModifier(m_text[end])) ++end;
        if (end < m_text.size()) ++end;
        const std::string_view sequence = m_text.substr(at, end - at);
        std::string hint = " (write \"%%\" for a literal \"%\")";
        if (sequence.size() > 2 && sequence.ends_with('d') && isDigit(sequence[1]) && sequence[1] != '0')
            hint = fmt::format(" (frame numbers are padded with zeros only: \"%0{}\")", sequence.substr(1));
        fail(at, fmt::format("expected \"%d\", \"%0Nd\" or \"%%\", found {} at column {}{}", quoted(sequence),
                             column(at), hint));
    }

    void literal(char c) { (width > 0 ? suffix : prefix) += c; }

    void placeholder(std::size_t begin, std::size_t end, int placeholderWidth) {
        if (width > 0)
            fail(begin, fmt::format("expected at most one frame placeholder, found {} at column {} and {} at column {}",
                                    quoted(m_text.substr(m_firstBegin, m_firstEnd - m_firstBegin)),
                                    column(m_firstBegin), quoted(m_text.substr(begin, end - begin)), column(begin)));
        width = placeholderWidth;
        m_firstBegin = begin;
        m_firstEnd = end;
    }

    std::string_view m_text;
    std::string_view m_origin;
    std::size_t m_firstBegin = 0, m_firstEnd = 0;
};

// The frame number as the placeholder writes it: printf's %0Nd, whose sign counts toward N.
std::string formatFrame(std::int32_t frame, int width) { return fmt::format("{:0{}d}", frame, width); }

}  // namespace

OutputPattern OutputPattern::parse(std::string text, std::string_view origin) {
    PatternScanner scanner(text, origin);
    if (text.empty()) scanner.fail(0, "the pattern is empty: expected a file path such as \"renders/shot.####.exr\"");
    if (const std::size_t nul = text.find('\0'); nul != std::string::npos)
        scanner.fail(nul,
                     fmt::format("a path cannot contain a NUL character, found one at column {}", scanner.column(nul)));
    const std::size_t slash = text.rfind('/');
    const std::size_t nameBegin = slash == std::string::npos ? 0 : slash + 1;
    const std::string_view name = std::string_view(text).substr(nameBegin);
    if (name.empty() || name == "." || name == "..")
        scanner.fail(nameBegin, fmt::format("expected a file name after the last \"/\", found {} at column {}",
                                            name.empty() ? std::string("nothing") : quoted(name) + ", a folder,",
                                            scanner.column(nameBegin)));
    scanner.scanFileName(nameBegin);

    OutputPattern pattern;
    pattern.m_folder = text.substr(0, nameBegin);
    pattern.m_prefix = std::move(scanner.prefix);
    pattern.m_suffix = std::move(scanner.suffix);
    pattern.m_width = scanner.width;
    pattern.m_text = std::move(text);
    return pattern;
}

std::string OutputPattern::framePath(std::int32_t frame) const {
    if (m_width == 0) return m_folder + m_prefix;
    return m_folder + m_prefix + formatFrame(frame, m_width) + m_suffix;
}

std::filesystem::path OutputPattern::folder() const {
    if (m_folder.empty()) return {};
    // Keep a root folder's only slash ("/shot.exr" -> "/"); drop the separator otherwise.
    const std::size_t end = m_folder.find_last_not_of('/');
    return end == std::string::npos ? std::filesystem::path("/") : std::filesystem::path(m_folder.substr(0, end + 1));
}

bool OutputPattern::matchesFileName(std::string_view fileName) const {
    if (m_width == 0) return fileName == m_prefix;
    if (fileName.size() <= m_prefix.size() + m_suffix.size() || !fileName.starts_with(m_prefix) ||
        !fileName.ends_with(m_suffix))
        return false;
    const std::string_view number =
        fileName.substr(m_prefix.size(), fileName.size() - m_prefix.size() - m_suffix.size());
    std::int32_t frame = 0;
    const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), frame);
    // Formatting the number back rejects "+7", "007" for "####", and "-0".
    return error == std::errc() && end == number.data() + number.size() && formatFrame(frame, m_width) == number;
}

std::string withDefaultFramePlaceholder(std::string_view pattern, int digits, std::string_view origin) {
    if (digits < 1 || digits > kMaxFramePlaceholderWidth)
        throw Error(fmt::format("withDefaultFramePlaceholder: digits must be from 1 to {}, found {}",
                                kMaxFramePlaceholderWidth, digits));
    const OutputPattern parsed = OutputPattern::parse(std::string(pattern), origin);
    if (parsed.hasFramePlaceholder()) return std::string(pattern);
    const std::size_t slash = pattern.rfind('/');
    const std::size_t nameBegin = slash == std::string_view::npos ? 0 : slash + 1;
    // The extension starts at the file name's last '.', unless that dot starts the name
    // (".hidden" has none), as std::filesystem::path::extension() decides.
    const std::size_t dot = pattern.rfind('.');
    const std::size_t insertAt = dot != std::string_view::npos && dot > nameBegin ? dot : pattern.size();
    return fmt::format("{}.{}{}", pattern.substr(0, insertAt), std::string(std::size_t(digits), '#'),
                       pattern.substr(insertAt));
}

}  // namespace versor
