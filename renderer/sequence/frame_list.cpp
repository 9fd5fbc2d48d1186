#include "renderer/sequence/frame_list.h"

#include <algorithm>
#include <array>

#include <fmt/format.h>

#include "renderer/core/error.h"
#include "renderer/sequence/sequence_error.h"

namespace versor {

namespace {

constexpr std::int64_t kMinFrame = std::numeric_limits<std::int32_t>::min();
constexpr std::int64_t kMaxFrame = std::numeric_limits<std::int32_t>::max();

bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

// Dashes that look like "-" and arrive by copying from a document or a web page.
constexpr std::array<std::string_view, 4> kLookalikeDashes = {"\u2010", "\u2013", "\u2014", "\u2212"};

// A recursive-descent parser over one list; `m_pos` is a byte offset into the text.
class FrameListParser {
public:
    FrameListParser(std::string_view text, std::string_view origin) : m_text(text), m_origin(origin) {}

    std::vector<std::int32_t> parse() {
        skipSpace();
        if (m_pos == m_text.size())
            fail(m_pos, "the list is empty: expected frames such as \"12\", \"1-240\" or \"1-240x2\"");
        for (;;) {
            parseItem();
            if (m_pos == m_text.size()) break;
            ++m_pos;  // the ',' that parseItem() stopped at
        }
        if (!std::is_sorted(m_frames.begin(), m_frames.end())) std::sort(m_frames.begin(), m_frames.end());
        m_frames.erase(std::unique(m_frames.begin(), m_frames.end()), m_frames.end());
        return std::move(m_frames);
    }

private:
    [[noreturn]] void fail(std::size_t offset, const std::string& reason) const {
        throw SequenceError(std::string(m_origin), std::string(m_text), columnAt(m_text, offset), reason);
    }

    std::size_t column(std::size_t offset) const { return columnAt(m_text, offset); }

    void skipSpace() {
        while (m_pos < m_text.size() && isSpace(m_text[m_pos])) ++m_pos;
    }

    bool atItemEnd() const { return m_pos == m_text.size() || m_text[m_pos] == ','; }

    // What stands at `offset`, for "found ...": the rest of the item, or what ends it.
    std::string found(std::size_t offset) const {
        if (offset >= m_text.size()) return "nothing";
        if (m_text[offset] == ',') return "\",\"";
        std::size_t end = m_text.find(',', offset);
        if (end == std::string_view::npos) end = m_text.size();
        while (end > offset + 1 && isSpace(m_text[end - 1])) --end;
        return quoted(m_text.substr(offset, end - offset));
    }

    // "found X at column N", with a hint for the two mistakes that look right to the eye.
    std::string foundAt(std::size_t offset) const {
        std::string text = fmt::format("found {} at column {}", found(offset), column(offset));
        const std::string_view rest = m_text.substr(std::min(offset, m_text.size()));
        if (!rest.empty() && isSpace(rest.front())) text += " (ranges are written without spaces, e.g. \"1-240x2\")";
        for (const std::string_view dash : kLookalikeDashes)
            if (rest.starts_with(dash)) text += fmt::format(" (\"{}\" is not the ASCII hyphen-minus \"-\")", dash);
        return text;
    }

    // The item so far, quoted, for "after ...".
    std::string itemSoFar() const { return quoted(m_text.substr(m_itemStart, m_pos - m_itemStart)); }

    // An optionally negative decimal integer at m_pos, or nothing (m_pos unchanged). The value
    // saturates just past the 32-bit range, which is all the range check needs to know.
    bool readInteger(std::int64_t& value) {
        std::size_t p = m_pos;
        const bool negative = p < m_text.size() && m_text[p] == '-';
        if (negative) ++p;
        if (p == m_text.size() || !isDigit(m_text[p])) return false;
        std::int64_t magnitude = 0;
        for (; p < m_text.size() && isDigit(m_text[p]); ++p)
            magnitude = std::min(magnitude * 10 + (m_text[p] - '0'), kMaxFrame + 2);
        value = negative ? -magnitude : magnitude;
        m_pos = p;
        return true;
    }

    std::int32_t parseFrame(const std::string& expected) {
        const std::size_t start = m_pos;
        std::int64_t value = 0;
        if (!readInteger(value)) fail(start, fmt::format("expected {}, {}", expected, foundAt(start)));
        if (value < kMinFrame || value > kMaxFrame)
            fail(start, fmt::format("a frame number must be from {} to {}, found {} at column {}", kMinFrame, kMaxFrame,
                                    quoted(m_text.substr(start, m_pos - start)), column(start)));
        return std::int32_t(value);
    }

    std::int32_t parseStep() {
        const std::size_t start = m_pos;
        std::int64_t value = 0;
        if (!readInteger(value) || value <= 0)
            fail(start, fmt::format("a step must be a positive integer, {}", foundAt(start)));
        if (value > kMaxFrame)
            fail(start, fmt::format("a step must be at most {}, found {} at column {}", kMaxFrame,
                                    quoted(m_text.substr(start, m_pos - start)), column(start)));
        return std::int32_t(value);
    }

    void parseItem() {
        skipSpace();
        m_itemStart = m_pos;
        if (atItemEnd()) fail(m_pos, fmt::format("expected a frame or a range, {} (an empty item)", foundAt(m_pos)));
        const std::int32_t first = parseFrame("a frame number");
        std::int32_t last = first;
        std::int32_t step = 1;
        const char* allowedNext = "\"-\", \",\" or the end of the list";
        if (m_pos < m_text.size() && m_text[m_pos] == 'x')
            fail(m_pos, fmt::format("a step needs a range such as \"1-240x2\", found {} after {} at column {}",
                                    found(m_pos), itemSoFar(), column(m_pos)));
        if (m_pos < m_text.size() && m_text[m_pos] == '-') {
            ++m_pos;
            last = parseFrame(fmt::format("a number after {}", itemSoFar()));
            allowedNext = "\"x\", \",\" or the end of the list";
            if (m_pos < m_text.size() && m_text[m_pos] == 'x') {
                ++m_pos;
                step = parseStep();
                allowedNext = "\",\" or the end of the list";
            }
        }
        const std::size_t itemEnd = m_pos;
        skipSpace();
        if (!atItemEnd()) {
            // Report the offence where it starts: a space inside a range, not the text after it.
            const std::size_t at =
                itemEnd < m_pos && !atItemEnd() && (m_text[m_pos] == '-' || m_text[m_pos] == 'x') ? itemEnd : m_pos;
            m_pos = itemEnd;
            fail(at, fmt::format("expected {} after {}, {}", allowedNext, itemSoFar(), foundAt(at)));
        }
        const std::string_view item = m_text.substr(m_itemStart, itemEnd - m_itemStart);
        if (last < first)
            fail(m_itemStart, fmt::format("a range must not end before it starts, found {} ({} > {}) at column {}",
                                          quoted(item), first, last, column(m_itemStart)));
        addFrames(first, last, step, item);
    }

    void addFrames(std::int32_t first, std::int32_t last, std::int32_t step, std::string_view item) {
        const std::int64_t count = (std::int64_t(last) - first) / step + 1;
        m_count += count;
        if (m_count > std::int64_t(kMaxFrameListFrames))
            fail(m_itemStart, fmt::format("more than {} frames: {} at column {} brings the count to {}",
                                          kMaxFrameListFrames, quoted(item), column(m_itemStart), m_count));
        // Filled by index rather than push_back: a long range is one allocation and a tight loop.
        const std::size_t start = m_frames.size();
        m_frames.resize(start + std::size_t(count));
        for (std::int64_t i = 0; i < count; ++i) m_frames[start + std::size_t(i)] = std::int32_t(first + i * step);
    }

    std::string_view m_text;
    std::string_view m_origin;
    std::size_t m_pos = 0;
    std::size_t m_itemStart = 0;
    std::int64_t m_count = 0;  // frames as written, duplicates included
    std::vector<std::int32_t> m_frames;
};

}  // namespace

std::vector<std::int32_t> parseFrameList(std::string_view text, std::string_view origin) {
    return FrameListParser(text, origin).parse();
}

std::string formatFrameList(std::span<const std::int32_t> frames, std::size_t maxItems) {
    std::string text;
    std::size_t items = 0;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        if (items == maxItems) return text + (items > 0 ? ", ..." : "...");
        if (items++ > 0) text += ", ";
        // The longest run with a constant positive step starting at i.
        std::size_t j = i;
        std::int64_t step = 0;
        if (i + 1 < frames.size()) step = std::int64_t(frames[i + 1]) - frames[i];
        if (step > 0)
            while (j + 1 < frames.size() && std::int64_t(frames[j + 1]) - frames[j] == step) ++j;
        const std::size_t length = j - i + 1;
        // A pair with a step above 1 reads better as two frames ("1, 5", not "1-5x4").
        if (length >= 3 || (length == 2 && step == 1)) {
            text += step == 1 ? fmt::format("{}-{}", frames[i], frames[j])
                              : fmt::format("{}-{}x{}", frames[i], frames[j], step);
            i = j;
        } else {
            text += fmt::format("{}", frames[i]);
        }
    }
    return text;
}

void checkFramesInRange(std::span<const std::int32_t> frames, std::int32_t first, std::int32_t last,
                        std::string_view text, std::string_view origin) {
    if (first > last)
        throw Error(fmt::format("the animation's frame range is empty: first frame {} > last frame {}", first, last));
    std::vector<std::int32_t> outside;
    for (const std::int32_t frame : frames)
        if (frame < first || frame > last) outside.push_back(frame);
    if (outside.empty()) return;
    const std::string range = first == last ? fmt::format("frame {}", first) : fmt::format("frames {}-{}", first, last);
    std::string reason = fmt::format("frame {} is outside the animation ({})", outside.front(), range);
    if (outside.size() > 1)
        reason +=
            fmt::format("; {} frames of the list are outside it: {}", outside.size(), formatFrameList(outside, 4));
    throw SequenceError(std::string(origin), std::string(text), 0, reason);
}

}  // namespace versor
