// One C-PRM planner on its own (no hybridization, no shortcut pass): what a
// query returns is a drivable, collision-free path the independent checker
// accepts, at the cost it reports, the same for the same seed.
#include "plan/cprm_planner.h"

#include <gtest/gtest.h>

#include <numbers>
#include <string>
#include <utility>

#include "plan/cost_model.h"
#include "support/path_checker.h"

namespace hypark {
namespace {

/// A 30 m × 20 m lot with a 4 m × 6 m block between start and goal. The
/// collision world's frame is the problem's (no local origin): the planner's
/// paths are checked as they come.
PlanProblem aroundABlock() {
  PlanProblem p;
  p.name = "around a block";
  p.world.bounds = {-15, -10, 15, 10};
  p.world.obstacles.push_back(
      {.kind = ObstacleKind::Polygon, .id = "block", .points = {{-2, -3}, {2, -3}, {2, 3}, {-2, 3}}});
  p.start = {-10, 0, 0};
  p.goal = {10, 0, 0};
  return p;
}

CprmConfig seeded(std::uint64_t seed) {
  CprmConfig config;
  config.seed = seed;
  config.time_budget_ms = 60000.0;  // correctness, not speed, is under test
  return config;
}

struct Planned {
  PlanProblem problem;
  CollisionWorld world;
  CprmPlanner planner;
  CostWeights weights;
  Planned(PlanProblem p, const CprmConfig& config)
      : problem(std::move(p)),
        world(problem.world, problem.car, CollisionConfig{.margin_m = config.collision_margin_m}),
        planner(world, config),
        weights(config.weights) {}
  CprmOutcome query(const Pose2& start, const Pose2& goal) const {
    const QueryEscapes escapes(world, start, goal, EscapeConfig{});
    return planner.query(start, goal, escapes, costWorld(world, weights), Clock::time_point::max());
  }
};

void expectCheckedPath(const CprmOutcome& o, PlanProblem problem, const Pose2& start, const Pose2& goal,
                       const std::string& label) {
  ASSERT_EQ(o.status, PlanStatus::Solved) << label << ": " << o.reason;
  problem.start = start;
  problem.goal = goal;
  const test::PathCheck check = test::checkPath(o.path, problem);
  EXPECT_TRUE(check.ok) << label << ": " << check.failure;
}

TEST(CprmPlanner, AQueryReturnsACheckedPathAtThePathCostItReports) {
  const Planned p(aroundABlock(), seeded(1));
  const CprmOutcome o = p.query(p.problem.start, p.problem.goal);
  expectCheckedPath(o, p.problem, p.problem.start, p.problem.goal, "around");
  const double recomputed =
      pathCost(o.path, CprmConfig{}.weights, {.clearance = [&](const Pose2& q) { return p.world.clearance(q); }});
  EXPECT_NEAR(o.cost, recomputed, 1e-9 * recomputed);
  // The block is in the way: the path is longer than the straight 20 m.
  EXPECT_GT(o.path.length(), 20.5);
  EXPECT_EQ(o.stats.control_nodes, static_cast<int>(p.planner.controlRoadmap().nodes().size()));
  EXPECT_EQ(o.stats.control_edges, static_cast<int>(p.planner.controlRoadmap().edges().size()));
  EXPECT_GE(o.stats.lazy_iterations, 1);
  EXPECT_GE(o.stats.edges_checked, o.stats.edges_rejected);
}

TEST(CprmPlanner, OneRoadmapAnswersManyQueries) {
  const Planned p(aroundABlock(), seeded(2));
  const Pose2 a{-10, 0, 0}, b{10, 0, 0}, c{0, -7, std::numbers::pi}, d{0, 7, -std::numbers::pi / 2};
  for (const auto& [from, to] : {std::pair{a, b}, std::pair{b, a}, std::pair{a, c}, std::pair{c, d}}) {
    const std::string label = "(" + std::to_string(from.x) + ", " + std::to_string(from.y) + ") → (" +
                              std::to_string(to.x) + ", " + std::to_string(to.y) + ")";
    expectCheckedPath(p.query(from, to), p.problem, from, to, label);
  }
}

TEST(CprmPlanner, TheSameSeedGivesTheSamePathAnotherSeedAnotherRoadmap) {
  const Planned first(aroundABlock(), seeded(3)), again(aroundABlock(), seeded(3)), other(aroundABlock(), seeded(4));
  const CprmOutcome a = first.query(first.problem.start, first.problem.goal);
  const CprmOutcome b = again.query(again.problem.start, again.problem.goal);
  const CprmOutcome a2 = first.query(first.problem.start, first.problem.goal);  // queries are const
  ASSERT_EQ(a.status, PlanStatus::Solved) << a.reason;
  EXPECT_EQ(a.path.segments(), b.path.segments());
  EXPECT_EQ(a.path.segments(), a2.path.segments());
  EXPECT_EQ(a.cost, b.cost);
  const auto& na = first.planner.controlRoadmap().nodes();
  const auto& no = other.planner.controlRoadmap().nodes();
  ASSERT_FALSE(na.empty());
  ASSERT_FALSE(no.empty());
  EXPECT_NE(na.front().x, no.front().x);
  expectCheckedPath(other.query(other.problem.start, other.problem.goal), other.problem, other.problem.start,
                    other.problem.goal, "seed 4");
}

TEST(CprmPlanner, AGoalBehindAWallAcrossTheLotIsNoPath) {
  PlanProblem problem = aroundABlock();
  problem.world.obstacles = {
      {.kind = ObstacleKind::Wall, .id = "across", .points = {{5, -11}, {5, 11}}, .width_m = 0.3}};
  const Planned p(problem, seeded(1));
  const CprmOutcome o = p.query(problem.start, problem.goal);
  EXPECT_EQ(o.status, PlanStatus::NoPath) << o.reason;
  EXPECT_TRUE(o.path.empty());
  // Both sides have a roadmap; no edge joins them.
  int left = 0, right = 0;
  for (const Point2& n : p.planner.controlRoadmap().nodes()) (n.x < 5 ? left : right) += 1;
  EXPECT_GT(left, 0);
  EXPECT_GT(right, 0);
  for (const ControlRoadmap::Edge& e : p.planner.controlRoadmap().edges()) {
    const auto& nodes = p.planner.controlRoadmap().nodes();
    EXPECT_EQ(nodes[static_cast<std::size_t>(e.u)].x < 5, nodes[static_cast<std::size_t>(e.v)].x < 5);
  }
}

}  // namespace
}  // namespace hypark
