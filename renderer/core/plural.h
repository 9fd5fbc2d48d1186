// Counted nouns in messages: "1 frame", "2 frames", "0 frames", "1.5 turns". English plurals
// by adding "s", which is all the nouns the messages count need.
#pragma once

#include <string>
#include <string_view>
#include <type_traits>

#include <fmt/core.h>

namespace versor {

/// A number that counts something: any arithmetic type but bool.
template <class T>
concept CountNumber = std::is_arithmetic_v<T> && !std::is_same_v<T, bool>;

/// `noun` as it reads after `count`: as given for 1 and -1, with "s" for any other count
/// (0 frames, 2 frames, 0.5 turns).
template <CountNumber Count>
std::string nounFor(Count count, std::string_view noun) {
    const bool one = count == Count(1) || (std::is_signed_v<Count> && count == Count(-1));
    return one ? std::string(noun) : std::string(noun) + 's';
}

/// `count` followed by its noun: plural(1, "frame") is "1 frame", plural(3, "frame") "3 frames".
/// A fraction is written as {:g} writes it: plural(1.5, "turn") is "1.5 turns".
template <CountNumber Count>
std::string plural(Count count, std::string_view noun) {
    if constexpr (std::is_floating_point_v<Count>)
        return fmt::format("{:g} {}", count, nounFor(count, noun));
    else
        return fmt::format("{} {}", count, nounFor(count, noun));
}

}  // namespace versor
