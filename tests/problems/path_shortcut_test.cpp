#include "plan/path_shortcut.h"

#include <gtest/gtest.h>

#include "plan/maneuver_planner.h"
#include "plan/reeds_shepp.h"
#include "problems/example_problems.h"
#include "support/path_checker.h"

namespace hypark {
namespace {

const Deadline kNoDeadline = Clock::time_point::max();

// Forward 10 m, back 5 m, forward 10 m: ends 15 m straight ahead.
Path zigZag() {
  Path p;
  p.append(Segment{.start = {0, 0, 0}, .length_m = 10.0, .curvature = 0.0, .gear = Gear::Forward});
  p.append(Segment{.start = p.end(), .length_m = 5.0, .curvature = 0.0, .gear = Gear::Reverse});
  p.append(Segment{.start = p.end(), .length_m = 10.0, .curvature = 0.0, .gear = Gear::Forward});
  return p;
}

PlanProblem openPlane(const Path& p) {
  PlanProblem problem;
  problem.world.bounds = {-30, -30, 30, 30};
  problem.start = p.start();
  problem.goal = p.end();
  return problem;
}

TEST(PathShortcut, StraightensADetourInTheOpen) {
  const Path p = zigZag();
  const PlanProblem problem = openPlane(p);
  const CollisionWorld world(problem.world, problem.car);
  const CostWeights w;
  const ShortcutOutcome r = shortcutPath(p, world, w, {}, ShortcutConfig{}, kNoDeadline);
  EXPECT_GE(r.improvements, 1);
  EXPECT_NEAR(r.path.length(), 15.0, 1e-6);
  EXPECT_EQ(countCusps(r.path), 0);
  EXPECT_NEAR(r.cost, pathCost(r.path, w), 1e-9);
  EXPECT_LT(r.cost, pathCost(p, w));
  const test::PathCheck check = test::checkPath(r.path, problem);
  EXPECT_TRUE(check.ok) << check.failure;
}

// A post on the straight line from (0, 0) to (15, 0), and the way round it
// through a pose 4.5 m aside.
struct PostInTheWay {
  PlanProblem problem;
  Path path;
  PostInTheWay() {
    problem.world.bounds = {-30, -30, 30, 30};
    problem.start = {0, 0, 0};
    problem.goal = {15, 0, 0};
    problem.world.obstacles.push_back(Obstacle{
        .kind = ObstacleKind::Polygon, .id = "post", .points = {{7.3, -0.3}, {7.9, -0.3}, {7.9, 0.3}, {7.3, 0.3}}});
    const double rmin = problem.car.minTurningRadius_m();
    const Pose2 aside{7.5, 4.5, 0.0};
    path = reedsSheppShortest(problem.start, aside, rmin);
    path.append(reedsSheppShortest(aside, problem.goal, rmin));
  }
};

TEST(PathShortcut, GoesAroundWhatIsInTheWay) {
  const PostInTheWay post;
  const PlanProblem& problem = post.problem;
  const Path& p = post.path;
  const CollisionWorld world(problem.world, problem.car);
  ASSERT_FALSE(world.collides(p));
  const CostWeights w;
  const ShortcutOutcome r = shortcutPath(p, world, w, {}, ShortcutConfig{}, kNoDeadline);
  EXPECT_GE(r.improvements, 1);
  EXPECT_LT(r.cost, pathCost(p, w));
  const test::PathCheck check = test::checkPath(r.path, problem);
  EXPECT_TRUE(check.ok) << check.failure;
}

TEST(PathShortcut, NeverCostlierAndKeepsTheMinimumStroke) {
  for (const std::string& name : exampleNames()) {
    const PlanProblem problem = exampleProblem(name);
    HybridConfig cfg;
    cfg.k = 1;
    cfg.cprm.time_budget_ms = 60000.0;
    const PlanResult plain = planManeuver(problem, cfg);
    ASSERT_TRUE(plain.solved()) << name;
    const CollisionWorld world(problem.world, problem.car);
    const CostWorld clearance{.clearance = [&](const Pose2& q) { return world.clearance(q); }};
    // Back in the world's frame: the plan is in the problem's frame, which is the world's.
    for (const double min_stroke : {0.0, 1.0}) {
      const ShortcutOutcome r = shortcutPath(plain.path, world, cfg.cprm.weights, clearance,
                                             ShortcutConfig{.min_stroke_m = min_stroke}, kNoDeadline);
      EXPECT_LE(r.cost, pathCost(plain.path, cfg.cprm.weights, clearance) + 1e-9) << name;
      const test::PathCheck check = test::checkPath(r.path, problem);
      EXPECT_TRUE(check.ok) << name << ": " << check.failure;
      if (r.improvements > 0)
        for (const double s : strokeLengths(r.path)) EXPECT_GE(s, min_stroke - 1e-9) << name;
    }
  }
}

TEST(PathShortcut, WorkIsCountedNotTimed) {
  const Path p = zigZag();
  const PlanProblem problem = openPlane(p);
  const CollisionWorld world(problem.world, problem.car);
  const ShortcutOutcome none =
      shortcutPath(p, world, CostWeights{}, {}, ShortcutConfig{.max_candidates = 0}, kNoDeadline);
  EXPECT_EQ(none.improvements, 0);
  EXPECT_EQ(none.path.segments(), p.segments());
  const ShortcutOutcome a = shortcutPath(p, world, CostWeights{}, {}, ShortcutConfig{}, kNoDeadline);
  const ShortcutOutcome b = shortcutPath(p, world, CostWeights{}, {}, ShortcutConfig{}, kNoDeadline);
  EXPECT_EQ(a.path.segments(), b.path.segments());
  EXPECT_EQ(a.candidates, b.candidates);
}

// A straight drive along a wall within the safe distance: every shortcut
// between two of its states is the stretch itself (line-arc-line and
// Reeds-Shepp both find it), and two samplings of its clearance differ by
// a little. Such redrawn stretches must cost neither a check nor a "gain".
TEST(PathShortcut, ARedrawnStretchIsNeitherCheckedNorTaken) {
  PlanProblem problem;
  problem.world.bounds = {-10, -10, 60, 10};
  problem.world.obstacles.push_back(
      Obstacle{.kind = ObstacleKind::Polygon, .id = "wall", .points = {{-5, 1.15}, {55, 1.15}, {55, 1.5}, {-5, 1.5}}});
  Path p;
  p.append(Segment{.start = {0, 0, 0}, .length_m = 45.0, .curvature = 0.0, .gear = Gear::Forward});
  const CollisionWorld world(problem.world, problem.car);
  ASSERT_FALSE(world.collides(p));
  const CostWeights w;
  const CostWorld clearance{.clearance = [&](const Pose2& q) { return world.clearance(q); }};
  ASSERT_GT(pathCost(p, w, clearance), pathCost(p, w) + 1.0) << "the wall must be within the safe distance";
  const ShortcutOutcome r = shortcutPath(p, world, w, clearance, ShortcutConfig{}, kNoDeadline);
  EXPECT_EQ(r.improvements, 0);
  EXPECT_EQ(r.checks, 0);
  EXPECT_EQ(r.path.segments(), p.segments());
}

// The probe budget ends the pass after that many probed connections,
// whatever the probes found: with one, the pass probes the straight line
// through the post (the farthest jump comes first), finds it blocked, and
// stops where a larger budget goes round.
TEST(PathShortcut, TheProbeBudgetCountsProbedConnections) {
  const PostInTheWay post;
  const PlanProblem& problem = post.problem;
  const Path& p = post.path;
  const CollisionWorld world(problem.world, problem.car);
  const CostWeights w;
  const ShortcutOutcome one = shortcutPath(p, world, w, {}, ShortcutConfig{.max_probed = 1}, kNoDeadline);
  EXPECT_EQ(one.probed, 1);
  EXPECT_EQ(one.checks, 0);
  EXPECT_EQ(one.improvements, 0);
  const ShortcutOutcome all = shortcutPath(p, world, w, {}, ShortcutConfig{}, kNoDeadline);
  EXPECT_GT(all.probed, 1);
  EXPECT_LE(all.checks, all.probed);
  EXPECT_GE(all.improvements, 1);
}

}  // namespace
}  // namespace hypark
