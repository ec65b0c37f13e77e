#pragma once

#include <chrono>

namespace hypark {

/// The planner's clock: deadlines and phase timings (monotonic).
using Clock = std::chrono::steady_clock;

/// Milliseconds of wall time since `t0`.
inline double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace hypark
