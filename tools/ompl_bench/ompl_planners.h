#pragma once

#include <cstdint>
#include <string>

#include "ompl_bench/planner_run.h"
#include "plan/plan_problem.h"

namespace hypark::bench {

/// The OMPL configurations the benchmark runs (OMPL 1.5, geometric planners,
/// Reeds–Shepp state space, hypark's collision world; see OmplCarSpace).
enum class OmplPlanner {
  RrtConnectSimplified,  ///< RRTConnect's first solution, then PathSimplifier::simplifyMax
  RrtStar,               ///< RRT* minimising length until the budget is spent
  RrtConnectHybridized,  ///< 6 × (RRTConnect + simplifyMax), then OMPL's PathHybridization
  BitStar,               ///< BIT* minimising length until the budget is spent
};

/// One OMPL run with OMPL's process-wide seed set to `seed` first. OMPL seeds
/// every sampler from that global seed only until the first random number is
/// drawn, so call this in a fresh process (see runIsolated) for runs that
/// repeat. `budget_ms` is the planner's wall-time budget: for the
/// first-solution planners the most they may take, for RRT*/BIT* the time
/// they optimise.
PlannerRun runOmplPlanner(const PlanProblem& problem, OmplPlanner planner, double budget_ms, std::uint32_t seed);

}  // namespace hypark::bench
