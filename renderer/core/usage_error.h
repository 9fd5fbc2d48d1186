// The error for a bad command-line value, which every subcommand reports with exit status 2.
#pragma once

#include "renderer/core/error.h"

namespace versor {

/// A bad command-line value: an option's text that does not parse, or a value outside what the
/// option allows (some are checked only once the scene or model they apply to is known).
class UsageError : public Error {
public:
    using Error::Error;
};

}  // namespace versor
