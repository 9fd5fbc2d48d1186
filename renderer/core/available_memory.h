// How much memory the machine can give this process now, to refuse an allocation that cannot
// succeed with a message instead of a std::bad_alloc (or the kernel's OOM killer) later.
#pragma once

#include <cstdint>
#include <optional>

namespace versor {

/// MemAvailable from /proc/meminfo (what the kernel estimates can be allocated without
/// swapping), or, without it, the machine's physical memory; nothing when neither is known.
std::optional<std::uint64_t> availableMemoryBytes();

}  // namespace versor
