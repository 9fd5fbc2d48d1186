// Durations as the progress lines and the batch and farm reports print them: tenths of a second
// under a minute ("12.3 s"), then minutes and seconds ("4:05 min"), then hours ("2:03:04 h").
#pragma once

#include <string>

namespace versor {

/// `seconds` as "0.0 s" .. "59.9 s", "1:00 min" .. "59:59 min", "1:00:00 h" and on. Beyond a
/// minute the seconds are cut, as a clock shows them; from 59.95 s, which tenths would round
/// to "60.0 s", the minutes form starts. A negative duration gets a leading "-" (a bad clock or
/// report, shown as it is); NaN and infinities are "unknown".
std::string formatSeconds(double seconds);

}  // namespace versor
