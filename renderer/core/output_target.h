// The one check every file Versor writes passes before anything is written and again just
// before its final rename (renderer/image/atomic_file.h): users run as root, where a rename
// replaces anything, so only a regular file that is not one of the run's inputs may be
// replaced. Refused:
// - anything that exists under the name and is not a regular file: a device (/dev/null,
//   /dev/full), a FIFO, a socket, a folder;
// - a symbolic link, whatever it points to. The rename would replace the link itself, not its
//   target, and writing through it instead would let a link (perhaps planted in a shared
//   output folder) aim a root process's output at any file on the system. A link is the
//   user's to resolve: name its target, or remove it;
// - one of this run's inputs (renderer/core/run_inputs.h), compared by device and inode.
#pragma once

#include <string>

namespace versor {

/// Throws IoError(path, reason) when `path` must not be written (see the file comment). A path
/// that does not exist, or cannot be examined (a missing folder, a file where a folder should
/// be), passes: creating it is then the writer's own check, with its own message.
void checkOutputTarget(const std::string& path);

}  // namespace versor
