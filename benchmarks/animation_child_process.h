// The benchmark's memory figures come from separate processes, one per instance count: in one
// process the allocator would reuse what the first world freed, and a peak would blur into the
// next. This re-executes the running program with other arguments and reads the peak resident
// size a process reached.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace versor::bench {

/// This process's peak resident set size so far, in KiB (VmHWM in /proc/self/status). Throws
/// versor::Error if it cannot be read.
std::size_t peakResidentKilobytes();

/// This process's resident set size now, in KiB (VmRSS in /proc/self/status). Throws
/// versor::Error if it cannot be read.
std::size_t residentKilobytes();

/// Runs this program again (/proc/self/exe) with `arguments`, waits for it, and returns what it
/// wrote to stdout; its stderr is this process's. Throws versor::Error if it cannot be started
/// or does not exit with status 0.
std::string runSelf(const std::vector<std::string>& arguments);

}  // namespace versor::bench
