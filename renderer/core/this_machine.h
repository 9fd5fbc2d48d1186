// Which machine and process wrote a file that may outlive its writer (a frame claim, the atomic
// writer's temporary), so that a later run can tell a dead writer's leftover from a live one's:
// the host name and the boot id together name this machine since its last boot, and a pid
// recorded with them can be checked for life there.
#pragma once

#include <cstdint>
#include <string>

namespace versor {

/// gethostname(), or "unknown-host".
std::string hostName();

/// /proc/sys/kernel/random/boot_id without its newline ("" where there is none).
std::string bootId();

/// 8 lower-case hex digits naming this machine since its boot (a fingerprint of hostName() and
/// bootId()), short enough for a file name and free of '.' and '-'.
const std::string& thisMachineToken();

/// Whether process `pid` runs on this machine (one we may not signal counts as running).
bool processRuns(std::int64_t pid);

}  // namespace versor
