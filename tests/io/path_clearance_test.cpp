// min_clearance_m means what it says: how close the car came to anything it
// must not touch, the workspace bounds included. Judged against the bounds
// distance of every sampled footprint, computed here from the corners alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <string>

#include "io/tpcap_reader.h"
#include "plan/maneuver_planner.h"
#include "support/tpcap_dir.h"

namespace hypark {
namespace {

/// computeMetrics' sample spacing for the reported path.
constexpr double kSpacing_m = 0.05;

/// Distance from the footprint at `pose` to the bounds' edges, from inside
/// (negative when a corner is outside).
double boundsDistance(const CarModel& car, const Bounds& b, const Pose2& pose) {
  double d = std::numeric_limits<double>::infinity();
  for (const Point2& c : car.footprint(pose))
    d = std::min({d, c.x - b.min_x, b.max_x - c.x, c.y - b.min_y, b.max_y - c.y});
  return d;
}

/// The smallest bounds distance over the samples of the planned path.
double closestApproachToBounds(const PlanProblem& problem, const PlanResult& r) {
  double closest = std::numeric_limits<double>::infinity();
  for (const PathSample& s : r.path.sample(kSpacing_m))
    closest = std::min(closest, boundsDistance(problem.car, problem.world.bounds, s.pose));
  return closest;
}

TEST(PathClearance, InACorridorWithoutObstaclesItIsTheDistanceToTheBounds) {
  // 4 m wide, 1.942 m car: no pose inside is more than 1.029 m from a side.
  PlanProblem p;
  p.name = "corridor";
  p.start = {0, 0, 0};
  p.goal = {20, 0, 0};
  p.world.bounds = {-5, -2, 30, 2};
  const PlanResult r = planManeuver(p, HybridConfig{});
  ASSERT_TRUE(r.solved()) << r.reason;
  const double widest = 2.0 - 0.5 * p.car.width_m;
  EXPECT_LE(r.metrics.min_clearance_m, widest + 1e-9);
  EXPECT_GT(r.metrics.min_clearance_m, 0.0);
  EXPECT_LE(r.metrics.min_clearance_m, closestApproachToBounds(p, r) + 1e-6);
}

TEST(PathClearance, OnThePublicTpcapCasesItIsNoMoreThanTheBoundsDistance) {
  for (int n = 1; n <= 10; ++n) {
    const PlanProblem p = readTpcapFile(test::tpcapCase(n));
    HybridConfig cfg;
    cfg.cprm.seed = 1;
    const PlanResult r = planManeuver(p, cfg);
    if (!r.solved()) continue;  // solving is measured elsewhere; here only what is reported
    // The metrics sample the same path in the planner's local frame: 1e-6 m
    // covers the shift back to the problem frame.
    EXPECT_LE(r.metrics.min_clearance_m, closestApproachToBounds(p, r) + 1e-6) << "Case" << n;
  }
}

}  // namespace
}  // namespace hypark
