// A walk over an OpenEXR file's headers that checks only their sizes, before OpenEXR reads
// them. OpenEXR 3.1 allocates each header attribute's declared size (up to 2 GB) before it
// reads the value, so a damaged file of a few hundred bytes made every reader of it (compare,
// --resume, textures) reserve gigabytes; found by tests/fuzz (fuzz_exr_compare, fuzz_exr_resume).
#pragma once

#include <string>

namespace versor {

/// Why the OpenEXR file at `path` must not be handed to OpenEXR: a header attribute that
/// declares more bytes than the file has left after it, e.g. `header attribute "Software"
/// declares 1884225536 bytes, but only 517 follow in the file`. Empty when every declared size
/// fits, and for anything this walk cannot judge (not OpenEXR, unreadable, cut short inside a
/// name): OpenEXR then reports the problem in its own words, at no cost.
std::string exrHeaderSizeProblem(const std::string& path);

}  // namespace versor
