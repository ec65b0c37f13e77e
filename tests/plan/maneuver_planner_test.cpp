#include "plan/maneuver_planner.h"

#include <gtest/gtest.h>

#include <numbers>

#include "problems/example_problems.h"
#include "io/tpcap_reader.h"
#include "support/path_checker.h"
#include "support/tpcap_dir.h"

namespace hypark {
namespace {

HybridConfig cprmOnly(std::uint64_t seed) {
  HybridConfig cfg;
  cfg.k = 1;
  cfg.cprm.seed = seed;
  // Correctness, not speed, is under test here (benchmarks measure speed):
  // a generous budget keeps slow or loaded machines from failing it.
  cfg.cprm.time_budget_ms = 60000.0;
  return cfg;
}

void expectValid(const PlanProblem& problem, const PlanResult& r, const std::string& label) {
  ASSERT_TRUE(r.solved()) << label << ": " << toString(r.status) << ": " << r.reason;
  const test::PathCheck check = test::checkPath(r.path, problem);
  EXPECT_TRUE(check.ok) << label << ": " << check.failure;
  EXPECT_NEAR(r.metrics.length_m, r.path.length(), 1e-9) << label;
  EXPECT_LE(r.metrics.max_abs_curvature, problem.car.maxCurvature() * (1 + 1e-12)) << label;
  EXPECT_GT(r.metrics.min_clearance_m, 0.0) << label;
}

TEST(ManeuverPlanner, SolvesTheBuiltInExamples) {
  for (const std::string& name : exampleNames()) {
    const PlanProblem p = exampleProblem(name);
    for (std::uint64_t seed : {1, 2, 3})
      expectValid(p, planManeuver(p, cprmOnly(seed)), name + " seed " + std::to_string(seed));
  }
}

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

TEST(ManeuverPlanner, ATinySafetyStopIsReportedAsSuch) {
  const PlanProblem p = readTpcapFile(test::tpcapCase(10));
  HybridConfig cfg = cprmOnly(1);
  cfg.cprm.time_budget_ms = 0.001;
  const PlanResult r = planManeuver(p, cfg);
  EXPECT_EQ(r.status, PlanStatus::BudgetExhausted);
  EXPECT_NE(r.reason.find("wall-clock safety stop"), std::string::npos) << r.reason;
}

TEST(ManeuverPlanner, ASpentWorkBudgetIsNamed) {
  const PlanProblem p = readTpcapFile(test::tpcapCase(10));
  HybridConfig cfg = cprmOnly(1);
  cfg.cprm.max_lazy_iterations = 1;  // the first route always needs its edges checked
  const PlanResult r = planManeuver(p, cfg);
  EXPECT_EQ(r.status, PlanStatus::BudgetExhausted);
  EXPECT_NE(r.reason.find("work budget"), std::string::npos) << r.reason;
}

TEST(ManeuverPlanner, ANarrowGapIsNotTakenForAWall) {
  // A gap 2.3 m wide (the car is 1.94 m): there is a way, and the planner
  // must not call it impossible.
  const PlanProblem p = wallAcross(2.3);
  const PlanResult r = planManeuver(p, cprmOnly(1));
  expectValid(p, r, "gap");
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

// A TPCAP case moved 1e10 m away in x and y, where neighbouring doubles are
// ~2e-6 m apart, so the moved inputs are rounded and not exactly the same
// problem: the plan (in its local frame) must still be the same plan to
// rounding: same status and cusps, the same length to 1e-6 relative, and a
// path the independent checker accepts in the far frame.
TEST(ManeuverPlanner, ATpcapCaseMovedTo1e10PlansAsItDoesNearTheOrigin) {
  const PlanProblem near = readTpcapFile(test::tpcapCase(2));
  constexpr double kFar = 1e10;
  PlanProblem far = near;
  far.start = {near.start.x + kFar, near.start.y + kFar, near.start.theta};
  far.goal = {near.goal.x + kFar, near.goal.y + kFar, near.goal.theta};
  for (Obstacle& o : far.world.obstacles)
    for (Point2& pt : o.points) pt = {pt.x + kFar, pt.y + kFar};
  const Bounds& nb = near.world.bounds;
  far.world.bounds = {nb.min_x + kFar, nb.min_y + kFar, nb.max_x + kFar, nb.max_y + kFar};
  ASSERT_NE(far.start.x - kFar, near.start.x) << "the move must round the inputs, or this is the exact test above";
  for (std::uint64_t seed : {1, 2, 3}) {
    const std::string label = "seed " + std::to_string(seed);
    HybridConfig cfg = cprmOnly(seed);
    cfg.k = 3;
    const PlanResult a = planManeuver(near, cfg);
    const PlanResult b = planManeuver(far, cfg);
    ASSERT_EQ(a.status, b.status) << label << ": " << b.reason;
    expectValid(near, a, "near, " + label);
    expectValid(far, b, "far, " + label);
    EXPECT_EQ(a.metrics.cusps, b.metrics.cusps) << label;
    EXPECT_NEAR(b.metrics.length_m, a.metrics.length_m, 1e-6 * a.metrics.length_m) << label;
    EXPECT_NEAR(b.cost, a.cost, 1e-6 * a.cost) << label;
    // The same maneuver, not always the same curve: moving the inputs to 1e10
    // rounds them by ~1e-6 m, which can decide a contact check of the
    // shortcut pass the other way and pick another, equally cheap shortcut.
    EXPECT_NEAR(b.metrics.duration_s, a.metrics.duration_s, 1e-6 * a.metrics.duration_s) << label;
  }
}

// The public TPCAP cases (data from outside this project, read from
// ../shared/benchmarks/tpcap or $HYPARK_TPCAP_DIR), several seeds each.
class TpcapCase : public ::testing::TestWithParam<int> {};

TEST_P(TpcapCase, SolvedAndEveryPathPassesTheChecker) {
  const PlanProblem p = readTpcapFile(test::tpcapCase(GetParam()));
  int solved = 0;
  for (std::uint64_t seed : {1, 2, 3, 4}) {
    const PlanResult r = planManeuver(p, cprmOnly(seed));
    if (!r.solved()) continue;
    ++solved;
    expectValid(p, r, p.name + " seed " + std::to_string(seed));
  }
  EXPECT_GE(solved, 3) << p.name;
}

INSTANTIATE_TEST_SUITE_P(PublicCases, TpcapCase, ::testing::Range(1, 11),
                         [](const ::testing::TestParamInfo<int>& info) { return "Case" + std::to_string(info.param); });

}  // namespace
}  // namespace hypark
