// Ctrl-C for long renders: the first SIGINT or SIGTERM asks the render to stop (frames already
// written stay, the frame in progress is dropped without a partial file); a second one kills
// the process at once, for a user who does not want to wait for tiles to finish.
#pragma once

#include <atomic>

namespace versor::tools {

/// Installs the handlers; returns the flag they set.
const std::atomic<bool>& installInterruptHandler();

/// True once an interrupt arrived.
bool interrupted();

}  // namespace versor::tools
