// The maneuver planner on the public TPCAP cases, read by the io layer.
#include <gtest/gtest.h>

#include "io/tpcap_reader.h"
#include "plan/maneuver_planner.h"
#include "support/planner_runs.h"
#include "support/tpcap_dir.h"

namespace hypark {
namespace {

using test::cprmOnly;
using test::expectValid;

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
