// The maneuver planner on the built-in example problems.
#include "plan/maneuver_planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "problems/example_problems.h"
#include "support/planner_runs.h"

namespace hypark {
namespace {

using test::cprmOnly;
using test::expectValid;

TEST(ManeuverPlanner, SolvesTheBuiltInExamples) {
  for (const std::string& name : exampleNames()) {
    const PlanProblem p = exampleProblem(name);
    for (std::uint64_t seed : {1, 2, 3})
      expectValid(p, planManeuver(p, cprmOnly(seed)), name + " seed " + std::to_string(seed));
  }
}

TEST(ManeuverPlanner, StartEqualToGoalIsSolvedWithNothingToDrive) {
  PlanProblem p = exampleProblem("parallel");
  p.goal = p.start;
  const PlanResult r = planManeuver(p, cprmOnly(1));
  EXPECT_TRUE(r.solved());
  EXPECT_TRUE(r.path.empty());
  EXPECT_EQ(r.metrics.length_m, 0.0);
  EXPECT_EQ(r.metrics.cusps, 0);
}

TEST(ManeuverPlanner, SameSeedGivesTheSamePathBitForBit) {
  const PlanProblem p = exampleProblem("reverse-in");
  const PlanResult a = planManeuver(p, cprmOnly(7));
  const PlanResult b = planManeuver(p, cprmOnly(7));
  ASSERT_TRUE(a.solved());
  EXPECT_EQ(a.path.segments(), b.path.segments());
  const PlanResult c = planManeuver(p, cprmOnly(8));
  ASSERT_TRUE(c.solved());
  EXPECT_NE(a.path.segments(), c.path.segments());  // the seed matters
}

TEST(ManeuverPlanner, StartOrGoalInCollisionIsAResultWithAReason) {
  PlanProblem p = exampleProblem("reverse-in");
  p.goal = {1.3, -2.5, std::numbers::pi / 2};  // on the parked car of space 0
  PlanResult r = planManeuver(p, cprmOnly(1));
  EXPECT_EQ(r.status, PlanStatus::GoalInCollision);
  EXPECT_NE(r.reason.find("goal"), std::string::npos);
  p = exampleProblem("reverse-in");
  p.start = {1.3, -2.5, std::numbers::pi / 2};
  r = planManeuver(p, cprmOnly(1));
  EXPECT_EQ(r.status, PlanStatus::StartInCollision);
}

TEST(ManeuverPlanner, FarFromTheOriginPlansExactlyAsNearIt) {
  // Coordinates on a 1/1024 m grid shifted by powers of two stay exact in
  // doubles, so the far problem is the same problem: the plan must be the
  // same bit for bit (this is what the local frame buys).
  auto quantize = [](double v) { return std::round(v * 1024.0) / 1024.0; };
  PlanProblem near = exampleProblem("reverse-in");
  auto q = [&](Pose2 p) { return Pose2{quantize(p.x), quantize(p.y), p.theta}; };
  near.start = q(near.start);
  near.goal = q(near.goal);
  for (Obstacle& o : near.world.obstacles)
    for (Point2& pt : o.points) pt = {quantize(pt.x), quantize(pt.y)};
  Bounds& nb = near.world.bounds;
  nb = {quantize(nb.min_x), quantize(nb.min_y), quantize(nb.max_x), quantize(nb.max_y)};
  PlanProblem far = near;
  const double dx = std::ldexp(1.0, 30), dy = -std::ldexp(1.0, 31);  // ~1e9 and ~-2e9
  auto move = [&](Pose2 p) { return Pose2{p.x + dx, p.y + dy, p.theta}; };
  far.start = move(near.start);
  far.goal = move(near.goal);
  for (Obstacle& o : far.world.obstacles)
    for (Point2& pt : o.points) pt = {pt.x + dx, pt.y + dy};
  far.world.bounds = {near.world.bounds.min_x + dx, near.world.bounds.min_y + dy, near.world.bounds.max_x + dx,
                      near.world.bounds.max_y + dy};
  const PlanResult a = planManeuver(near, cprmOnly(3));
  const PlanResult b = planManeuver(far, cprmOnly(3));
  ASSERT_TRUE(a.solved());
  ASSERT_TRUE(b.solved());
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) {
    EXPECT_EQ(a.path.segments()[i].length_m, b.path.segments()[i].length_m);
    EXPECT_EQ(a.path.segments()[i].curvature, b.path.segments()[i].curvature);
    EXPECT_EQ(a.path.segments()[i].gear, b.path.segments()[i].gear);
  }
  EXPECT_EQ(a.metrics.min_clearance_m, b.metrics.min_clearance_m);
  EXPECT_EQ(a.cost, b.cost);
}

}  // namespace
}  // namespace hypark
