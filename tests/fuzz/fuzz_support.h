// What every fuzz target shares: a private temporary folder, the input written to a file in it,
// and a warning sink that forgets. The rule of every target is the rule of the CLI: whatever the
// bytes, the code under test returns or throws versor::Error; any other exception escapes
// the target, and libFuzzer reports it as a crash ("deadly signal" after std::terminate).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "renderer/core/warnings.h"

namespace versor::fuzz {

/// A folder of this process's own under $TMPDIR (or /tmp), created on first use and removed at
/// exit. Targets resolve every relative path in their input against it and filter out inputs
/// that could name anything outside it, so a run never reads or writes beyond it.
const std::filesystem::path& privateFolder();

/// Writes `bytes` to `name` in privateFolder(), replacing what was there, and returns its path.
std::filesystem::path writeInput(const std::string& name, std::string_view bytes);

/// The input as text (a copy; the bytes may hold anything, NUL included).
inline std::string_view asText(const std::uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

/// Drops every warning. A fresh one per input: a sink remembers each text it has seen, so one
/// sink for a whole run would grow without bound.
class SilentWarningSink final : public WarningSink {
protected:
    void deliver(const Diagnostic&, const std::string&) override {}
};

}  // namespace versor::fuzz
