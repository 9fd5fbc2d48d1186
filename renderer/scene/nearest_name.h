// Typo suggestions for names the user got wrong: unknown keys, enum values, references to
// materials or objects. "postion" -> did you mean "position"?
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace versor {

/// Damerau-Levenshtein distance in its optimal-string-alignment form: the number of single-byte
/// insertions, deletions, substitutions and transpositions of adjacent bytes turning `a` into
/// `b` (no substring is edited twice). "postion" -> "position" is 1, "loook_ta" -> "look_at" is 2.
std::size_t editDistance(std::string_view a, std::string_view b);

/// The candidate a user most plausibly meant when writing `name`, or nothing if none is close.
/// Comparison ignores ASCII case. A candidate is close when its distance d satisfies
/// d <= max(|name|, 3) / 3 (one edit per three characters, as rustc suggests names) and
/// d < |candidate| (so "x" never suggests "y"). Ties go to the earlier candidate.
std::optional<std::string_view> nearestName(std::string_view name, std::span<const std::string_view> candidates);

/// The candidates as a readable list: "\"a\", \"b\", \"c\"". Lists at most `limit` names, then
/// ", ... (N more)".
std::string quotedList(std::span<const std::string_view> candidates, std::size_t limit = 24);

/// The hint to append to an error about `name`: "did you mean \"position\"?" when a candidate is
/// close, else "expected one of \"a\", \"b\", \"c\"" (or "" when there are no candidates).
std::string nameHint(std::string_view name, std::span<const std::string_view> candidates);

}  // namespace versor
