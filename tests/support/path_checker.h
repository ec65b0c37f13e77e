#pragma once

#include <string>

#include "core/path.h"
#include "plan/plan_problem.h"

namespace hypark::test {

/// What the independent checker found; `failure` names the first fault.
struct PathCheck {
  bool ok{true};
  std::string failure;
};

/// Checks a planned path against its problem with geometry of its own (no FCL,
/// nothing shared with the planner's collision code): consecutive poses meet
/// (1e-6 m, or 4 steps of the double grid at coordinates so large that 1e-6 m
/// is finer than it, e.g. ~8e-6 m at 1e10 m; 1e-6 rad), |κ| ≤ 1/R_min on every arc, the exact footprint is
/// inside the bounds and overlaps no obstacle at every `spacing_m` along the
/// path, and the path starts at the start and ends at the goal (1e-6).
PathCheck checkPath(const Path& path, const PlanProblem& problem, double spacing_m = 0.02);

}  // namespace hypark::test
