// The files this process has read as inputs (scene files, meshes and their MTL libraries,
// textures, environment maps, job files, plans, images compared), known by device and inode,
// so that no output of the run ever replaces one of them (renderer/core/output_target.h). A
// name is not enough: "./scene.json", "../x/scene.json" and a hard link all name one file.
// Process-wide, because a batch or a compare reads many inputs and writes many outputs, and
// every output is checked against all of them.
#pragma once

#include <optional>
#include <string>

namespace versor {

/// Records the file at `path` (following symbolic links) as an input of this run. A path that
/// cannot be examined is not recorded: it was not read either. Thread-safe.
void registerRunInput(const std::string& path);

/// The input, as it was named when registered, that `path` is the same file as (same device
/// and inode, following symbolic links); nullopt when it is none of them. An input since
/// deleted or replaced no longer counts (its inode may be reused by a new file). Thread-safe.
std::optional<std::string> runInputAt(const std::string& path);

}  // namespace versor
