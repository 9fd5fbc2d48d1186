#include "renderer/scene/nearest_name.h"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

namespace versor {
namespace {

char lowerAscii(char c) { return c >= 'A' && c <= 'Z' ? char(c - 'A' + 'a') : c; }

std::string lowerAscii(std::string_view s) {
    std::string lower(s);
    std::transform(lower.begin(), lower.end(), lower.begin(), [](char c) { return lowerAscii(c); });
    return lower;
}

}  // namespace

std::size_t editDistance(std::string_view a, std::string_view b) {
    // Three rolling rows of the classic dynamic programme: d[i][j] is the distance between the
    // first i bytes of a and the first j bytes of b; the transposition case looks two rows back.
    const std::size_t n = b.size();
    std::vector<std::size_t> twoBack(n + 1), previous(n + 1), current(n + 1);
    for (std::size_t j = 0; j <= n; ++j) previous[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        current[0] = i;
        for (std::size_t j = 1; j <= n; ++j) {
            const std::size_t substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
            current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
                current[j] = std::min(current[j], twoBack[j - 2] + 1);
            }
        }
        std::swap(twoBack, previous);
        std::swap(previous, current);
    }
    return previous[n];
}

std::optional<std::string_view> nearestName(std::string_view name, std::span<const std::string_view> candidates) {
    const std::string lowerName = lowerAscii(name);
    const std::size_t threshold = std::max<std::size_t>(name.size(), 3) / 3;
    std::optional<std::string_view> best;
    std::size_t bestDistance = 0;
    for (const std::string_view candidate : candidates) {
        const std::size_t distance = editDistance(lowerName, lowerAscii(candidate));
        const bool close = distance <= threshold && distance < candidate.size();
        if (close && (!best || distance < bestDistance)) {
            best = candidate;
            bestDistance = distance;
        }
    }
    return best;
}

std::string quotedList(std::span<const std::string_view> candidates, std::size_t limit) {
    std::string list;
    const std::size_t shown = std::min(limit, candidates.size());
    for (std::size_t i = 0; i < shown; ++i) {
        if (i > 0) list += ", ";
        list += fmt::format("\"{}\"", candidates[i]);
    }
    if (shown < candidates.size()) list += fmt::format(", ... ({} more)", candidates.size() - shown);
    return list;
}

std::string nameHint(std::string_view name, std::span<const std::string_view> candidates) {
    if (candidates.empty()) return {};
    if (const auto nearest = nearestName(name, candidates)) return fmt::format("did you mean \"{}\"?", *nearest);
    return "expected one of " + quotedList(candidates);
}

}  // namespace versor
