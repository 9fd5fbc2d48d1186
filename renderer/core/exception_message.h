// The last-resort handlers (main, and around each scene of a batch) turn any exception that
// escaped into an error message instead of a crash; this is the message.
#pragma once

#include <exception>
#include <string>

namespace versor {

/// e.what(), except for std::bad_alloc, whose what() says only "std::bad_alloc".
std::string describeException(const std::exception& e);

}  // namespace versor
