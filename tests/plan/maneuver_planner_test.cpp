#include "plan/maneuver_planner.h"

#include <gtest/gtest.h>

#include <numbers>

#include "support/planner_runs.h"

namespace hypark {
namespace {

using test::cprmOnly;
using test::expectValid;

TEST(ManeuverPlanner, SolvesTheOpenPlaneWithOneLocalMotion) {
  PlanProblem p;
  p.name = "open";
  p.world.bounds = {-20, -20, 20, 20};
  p.start = {0, 0, 0};
  p.goal = {8, 5, std::numbers::pi / 2};
  const PlanResult r = planManeuver(p, cprmOnly(1));
  expectValid(p, r, "open");
  EXPECT_EQ(r.metrics.cusps, 0);
}

// Start and goal 20 m apart with a 0.3 m wall across the way, open in the
// middle by `gap_m` (0: no gap).
PlanProblem wallAcross(double gap_m) {
  PlanProblem p;
  p.name = "wall";
  p.world.bounds = {-20, -20, 20, 20};
  p.start = {-10, 0, 0};
  p.goal = {10, 0, 0};
  const double h = 0.5 * gap_m;
  p.world.obstacles.push_back(
      Obstacle{.kind = ObstacleKind::Wall, .id = "low", .points = {{0, -20}, {0, -h}}, .width_m = 0.3});
  if (gap_m > 0)
    p.world.obstacles.push_back(
        Obstacle{.kind = ObstacleKind::Wall, .id = "high", .points = {{0, h}, {0, 20}}, .width_m = 0.3});
  else
    p.world.obstacles.back().points.back() = {0, 20};
  return p;
}

TEST(ManeuverPlanner, AWalledOffGoalHasNoPath) {
  const PlanProblem p = wallAcross(0.0);
  const PlanResult r = planManeuver(p, cprmOnly(1));
  EXPECT_EQ(r.status, PlanStatus::NoPath);
  // Shown impossible at once, not after the work budget.
  EXPECT_NE(r.reason.find("enclosed"), std::string::npos) << r.reason;
  EXPECT_EQ(r.roadmap.lazy_iterations, 0) << r.reason;
}

TEST(ManeuverPlanner, ANarrowGapIsNotTakenForAWall) {
  // A gap 2.3 m wide (the car is 1.94 m): there is a way, and the planner
  // must not call it impossible.
  const PlanProblem p = wallAcross(2.3);
  const PlanResult r = planManeuver(p, cprmOnly(1));
  expectValid(p, r, "gap");
}

}  // namespace
}  // namespace hypark
