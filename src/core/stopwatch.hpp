#pragma once
/// \file stopwatch.hpp
/// Wall-clock seconds since a steady_clock time point, for solver and benchmark timings.

#include <chrono>

namespace heddle {

using SteadyClock = std::chrono::steady_clock;

inline double seconds_since(SteadyClock::time_point t0) {
  return std::chrono::duration<double>(SteadyClock::now() - t0).count();
}

}  // namespace heddle
