#pragma once

#include <atomic>

#include "plan/plan_problem.h"
#include "plan/plan_result.h"
#include "plan/planner_config.h"

namespace hypark {

/// Plans a car maneuver for `problem`: the problem is moved into a local frame
/// (origin at the start position, so coordinates around 1e9 m plan exactly as
/// well as near 0), a collision world is built, C-PRM runs k times with
/// different seeds on a thread pool, and for k > 1 the solved runs' paths are
/// hybridized into one. The path comes back in the problem's frame with its
/// metrics, the inputs with theirs, and per-phase timings.
///
/// Outcomes are values (status + reason); std::invalid_argument is thrown only
/// for broken inputs (non-finite poses, bad vehicle or weights).
///
/// `cancel` (optional): once set, the query stops where it would stop for an
/// exhausted time budget (status budget_exhausted, reason "cancelled ..."),
/// or returns the best path found so far.
PlanResult planManeuver(const PlanProblem& problem, const HybridConfig& config,
                        const std::atomic<bool>* cancel = nullptr);

}  // namespace hypark
