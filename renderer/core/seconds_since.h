// Wall time since a moment, in seconds: what every timer in Versor reports (frame, scene,
// batch, probe and ETA times), read from the steady clock so that a clock change cannot make a
// time negative.
#pragma once

#include <chrono>

namespace versor {

/// Seconds from `start` to now on the steady clock.
inline double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace versor
