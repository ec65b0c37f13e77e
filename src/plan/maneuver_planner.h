#pragma once

#include <atomic>

#include "plan/plan_problem.h"
#include "plan/plan_result.h"
#include "plan/planner_config.h"
#include "plan/roadmap_key.h"

namespace hypark {

class RoadmapLibrary;

/// Plans a car maneuver for `problem`: the problem is moved into the lot's
/// frame (origin at the bounds' lower corner, lotOrigin(), so coordinates
/// around 1e9 m plan exactly as well as near 0, and a roadmap of the lot
/// serves any start and goal in it), a collision world is built, C-PRM runs k times with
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
///
/// `roadmaps` (optional): the roadmaps the plan needs are taken from it when
/// it holds them (by RoadmapKey) and those built are added, so later plans
/// in the same lot reuse them. The plan is the same, bit for bit, with or
/// without it. The roadmaps are built over problem.world alone; the
/// problem's lazy_obstacles are checked at query time.
PlanResult planManeuver(const PlanProblem& problem, const HybridConfig& config,
                        const std::atomic<bool>* cancel = nullptr, RoadmapLibrary* roadmaps = nullptr);

/// The origin of the frame the planner works in for `problem`: the lower
/// corner of its bounds (the start when the bounds are empty). It depends on
/// the lot alone, not on the start or goal.
Point2 lotOrigin(const PlanProblem& problem);

/// The key of the first roadmap a plan of `problem` with `config` queries
/// (run 0's, at the collision margin): what a roadmap file must hold to serve it.
RoadmapKey firstRoadmapKey(const PlanProblem& problem, const HybridConfig& config);

}  // namespace hypark
