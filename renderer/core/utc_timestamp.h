// The time stamps written into reports and claim files: UTC, ISO 8601, to the second, so that
// machines in different time zones write the same form and text order is time order.
#pragma once

#include <string>

namespace versor {

/// The current UTC time as "2024-05-01T10:00:00Z".
std::string utcTimestamp();

}  // namespace versor
