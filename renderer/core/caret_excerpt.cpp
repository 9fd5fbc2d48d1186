#include "renderer/core/caret_excerpt.h"

#include <algorithm>
#include <vector>

namespace versor {

namespace {

// Byte offsets at which each UTF-8 character of `text` starts, plus text.size() at the end.
std::vector<std::size_t> characterStarts(std::string_view text) {
    std::vector<std::size_t> starts;
    for (std::size_t i = 0; i < text.size(); ++i)
        if (!isUtf8ContinuationByte(text[i])) starts.push_back(i);
    starts.push_back(text.size());
    return starts;
}

}  // namespace

CaretExcerpt caretExcerpt(std::string_view text, std::size_t column) {
    const std::vector<std::size_t> starts = characterStarts(text);
    const std::size_t characters = starts.size() - 1;
    const std::size_t caret = std::min(column > 0 ? column - 1 : 0, characters);

    std::size_t first = 0;
    std::size_t last = characters;
    if (characters > kMaxExcerptCharacters) {
        first = caret > kExcerptContextBeforeCaret ? caret - kExcerptContextBeforeCaret : 0;
        last = std::min(characters, first + kMaxExcerptCharacters);
    }
    const std::string_view lead = first > 0 ? "..." : "";
    const std::string_view tail = last < characters ? "..." : "";

    CaretExcerpt excerpt;
    excerpt.shown.append(lead).append(text.substr(starts[first], starts[last] - starts[first])).append(tail);
    excerpt.pad.assign(lead.size(), ' ');
    for (std::size_t i = first; i < caret; ++i) excerpt.pad += text[starts[i]] == '\t' ? '\t' : ' ';
    return excerpt;
}

}  // namespace versor
