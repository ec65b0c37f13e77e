#pragma once

#include <string>
#include <vector>

#include "collision/collision_world.h"
#include "plan/approximate_roadmap.h"
#include "plan/control_roadmap.h"
#include "plan/cost_world.h"
#include "plan/cprm_roadmap.h"
#include "plan/plan_clock.h"
#include "plan/plan_result.h"
#include "plan/planner_config.h"
#include "plan/query_escapes.h"

namespace hypark {

/// What one C-PRM query found (in the collision world's frame).
struct CprmOutcome {
  PlanStatus status{PlanStatus::NoPath};
  std::string reason;
  Path path;
  double cost{0.0};
  RoadmapStats stats;
  std::vector<PhaseTiming> timings;
};

/// C-PRM (Song & Amato, IROS 2001) in the form of Berger et al. (RSS 2010
/// workshop): a control roadmap for a reduced body, an approximate roadmap of
/// line–arc–line motions in both gears, and a lazy query that checks the full
/// footprint only on the edges of the current cheapest route.
///
/// The roadmaps are built once (seeded) and reused by every query; a query
/// copies the motion graph, so queries are const and may run concurrently.
///
/// The search charges every term of the cost but one: the curvature jump at
/// the joint between two edges, which a (state, gear) vertex cannot know
/// (hybridization's edge-based search charges it too). The reported cost is
/// the exact pathCost() of the route.
class CprmPlanner {
 public:
  /// Builds its own roadmap from `config`.
  CprmPlanner(const CollisionWorld& world, const CprmConfig& config);
  /// Queries `roadmap` (built for this world); `config` gives the query's settings.
  CprmPlanner(const CollisionWorld& world, const CprmConfig& config, std::shared_ptr<const CprmRoadmap> roadmap);

  /// Plans from `start` to `goal`. Start and goal connect to nearby roadmap
  /// states through line–arc–line (either gear) or, where that is infeasible,
  /// a Reeds–Shepp curve. When no route exists, escape maneuvers from tight
  /// starts and goals are added and the search runs again.
  /// `escapes` belong to this start and goal (shared between runs); `cost`
  /// is what the cost's world terms measure (costWorld(world, weights, ...)).
  CprmOutcome query(const Pose2& start, const Pose2& goal, const QueryEscapes& escapes, const CostWorld& cost,
                    Deadline deadline) const;

  const ControlRoadmap& controlRoadmap() const { return roadmap_->control; }
  const ApproximateRoadmap& approximateRoadmap() const { return roadmap_->approx; }
  double buildMs() const { return roadmap_->build_ms; }

 private:
  const CollisionWorld& world_;
  CprmConfig config_;
  std::shared_ptr<const CprmRoadmap> roadmap_;
};

/// One seeded C-PRM run: builds a roadmap and queries it; when the roadmap
/// holds no route, a denser one (twice the samples, the next seed stream) is
/// built and queried, while the work budget lasts (`roadmap_rounds` roadmaps,
/// `roadmap_motion_budget` motions over all of them); then the run ends
/// budget_exhausted, naming the budget. It ends no_path, not growing
/// further, when a tight start or goal has no way out at this margin. The
/// deadline is only a safety stop (and cancellation). Timings and statistics
/// add up over the rounds. The roadmaps come from `rounds` when given (shared
/// with other runs of the query; they were made from this config's
/// sampling settings or from another run's), else each is built here.
CprmOutcome planCprm(const CollisionWorld& world, const CprmConfig& config, const Pose2& start, const Pose2& goal,
                     const QueryEscapes& escapes, const CostWorld& cost, Deadline deadline,
                     const RoadmapRounds* rounds = nullptr);

}  // namespace hypark
