// The errors of `versor farm` that are the user's to fix before anything is submitted: a farm
// folder that is not one, a submission into a folder that already holds a job, a bad array
// size. `versor farm` exits with the usage status (2) for these, and 1 for everything else
// (sbatch failing, a report it cannot read).
#pragma once

#include "renderer/core/error.h"

namespace versor {

/// A farm request that cannot be carried out as asked; what() names the folder or option.
class FarmInputError : public Error {
public:
    using Error::Error;
};

}  // namespace versor
