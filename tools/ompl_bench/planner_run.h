#pragma once

#include <cstdint>
#include <string>

#include "core/path.h"

namespace hypark::bench {

/// What one planner run returned: whether it claims a solution, how long it
/// took from problem to path (collision world construction included), and
/// the path in hypark's terms.
struct PlannerRun {
  bool solved{false};
  double wall_ms{0.0};
  Path path;
  std::string note;  ///< why it failed, or what it did ("6/6 inputs", ...)
};

}  // namespace hypark::bench
