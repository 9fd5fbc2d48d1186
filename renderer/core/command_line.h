// The command line this process was started with, kept process-wide so that what it writes (an
// EXR header) can say how it was made: a user can paste it into a shell and render the frame again.
#pragma once

#include <string>

namespace versor {

/// Records argv (main calls it once, first). Each argument a shell would split or expand is
/// quoted in single quotes.
void recordCommandLine(int argc, const char* const* argv);

/// The recorded command line, or "" when none was (a test, a library user).
const std::string& recordedCommandLine();

}  // namespace versor
