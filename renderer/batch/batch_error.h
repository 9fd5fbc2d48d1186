// The error of a batch that cannot start because of what it was asked to do: a job file line
// that does not parse, a scene file that does not exist, a bad override, two jobs writing one
// file, a bad shard. Distinct from a scene that fails while the batch runs (reported in the
// batch report, the rest go on), so `versor batch` can exit with the usage status before it
// writes anything.
#pragma once

#include "renderer/core/error.h"

namespace versor {

/// A batch whose input is wrong; what() names the place ("jobs.txt:3: ...").
class BatchInputError : public Error {
public:
    using Error::Error;
};

}  // namespace versor
