// Seconds between two points of a run, for the --timings figures.
#pragma once

#include <chrono>

namespace glskin::app {

using Clock = std::chrono::steady_clock;

// Seconds from `start` to now; then moves `start` to now, so consecutive calls time consecutive stages.
inline double seconds_since(Clock::time_point& start) {
  const Clock::time_point now = Clock::now();
  const double s = std::chrono::duration<double>(now - start).count();
  start = now;
  return s;
}

}  // namespace glskin::app
