// Fingerprints that name what made an output (a scene file's bytes, a frame's render settings,
// a batch's job list): FNV-1a, 64 bits, printed as 16 hex digits. Cheap and stable across
// builds and machines; not a security hash, and never used as one.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace versor {

/// FNV-1a (64-bit) of `text`'s bytes.
constexpr std::uint64_t fnv1a64(std::string_view text) {
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (const char c : text) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
    return h;
}

/// fnv1a64(text) as 16 lower-case hex digits.
std::string fingerprint(std::string_view text);

}  // namespace versor
