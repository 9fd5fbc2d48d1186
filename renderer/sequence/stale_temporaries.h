// Removing the temporaries a killed run left beside its frames (renderer/image/atomic_file.h),
// and only those: every render (with --resume or not) and every batch worker does it for its
// own output patterns before its first frame, so leftovers do not pile up in a folder that runs
// again and again. A temporary is removed only when its writer is known to be gone:
// - its name says it was made on this machine, since its last boot, by a process that no longer
//   runs (a pid reused since only delays the removal); or
// - it has not been modified for `staleAge`. A live writer creates its temporary after the
//   frame has rendered and renames it within seconds (encode, fsync, rename), so a temporary
//   that old belongs to a dead writer, whatever machine it ran on. A batch uses its claim
//   timeout here, the same judgement of "dead" its claims rest on (README, "Shared output
//   folders"); a writer stalled for longer may then see its commit fail, and its frame is
//   rendered again, never left half-written.
// A live concurrent worker's temporary (another pid here, or any machine's, fresh) is kept.
#pragma once

#include <chrono>
#include <filesystem>
#include <vector>

#include "renderer/sequence/output_pattern.h"

namespace versor {

/// How long an untouched temporary waits before it is taken for a dead writer's, when its name
/// cannot tell (the default claim timeout, renderer/batch/frame_claim.h).
inline constexpr std::chrono::milliseconds kDefaultStaleTemporaryAge = std::chrono::seconds(120);

/// Removes the leftover temporaries of `pattern`'s frames (leftoverTemporaries(),
/// frame_resume.h) whose writer is gone, by the rules of the file comment; returns the paths
/// removed, sorted. A file that cannot be removed stays (a later run tries again). No folder,
/// or a file in its place, has none. Throws IoError if the folder cannot be listed.
std::vector<std::filesystem::path> removeStaleTemporaries(
    const OutputPattern& pattern, std::chrono::milliseconds staleAge = kDefaultStaleTemporaryAge);

}  // namespace versor
