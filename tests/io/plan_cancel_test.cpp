// Cancelling a planning query from outside (what stopping a run does): the
// planner gives up at its next look at the time budget, whatever the budget.
#include <gtest/gtest.h>

#include <atomic>

#include "collision/collision_world.h"
#include "io/tpcap_reader.h"
#include "plan/escape_maneuver.h"
#include "plan/maneuver_planner.h"
#include "support/tpcap_dir.h"

namespace hypark {
namespace {

TEST(PlanCancel, ACancelledQueryGivesUpAsForAnExhaustedBudget) {
  const PlanProblem problem = readTpcapFile(test::tpcapCase(7));  // the slowest case (a 27-move escape)
  HybridConfig config;
  config.k = 6;
  config.cprm.time_budget_ms = 3.6e6;  // an hour: only the cancellation can stop it early
  const std::atomic<bool> cancel{true};
  const PlanResult r = planManeuver(problem, config, &cancel);
  EXPECT_EQ(r.status, PlanStatus::BudgetExhausted) << toString(r.status) << ": " << r.reason;
  EXPECT_EQ(r.reason, "cancelled before roadmap 1") << r.reason;  // no roadmap was built
  EXPECT_TRUE(r.path.segments().empty());
}

TEST(PlanCancel, TheEscapeSearchStopsAtTheDeadline) {
  // Case 7's goal is a slot 0.5 m longer than the car: its way out needs the
  // stroke search, the part that once (as a lattice search) ignored the budget.
  const PlanProblem problem = readTpcapFile(test::tpcapCase(7));
  const CollisionWorld world(problem.world, problem.car);
  EXPECT_FALSE(escapeManeuvers(world, problem.goal).empty());
  const std::atomic<bool> cancel{true};
  EXPECT_TRUE(escapeManeuvers(world, problem.goal, {}, Deadline(Clock::time_point::max(), &cancel)).empty());
  EXPECT_TRUE(escapeManeuvers(world, problem.goal, {}, Clock::now()).empty()) << "a deadline already passed";
}

TEST(PlanCancel, AnUnsetFlagChangesNothing) {
  const PlanProblem problem = readTpcapFile(test::tpcapCase(1));
  HybridConfig config;
  config.k = 2;
  const std::atomic<bool> cancel{false};
  const PlanResult with = planManeuver(problem, config, &cancel), without = planManeuver(problem, config);
  ASSERT_TRUE(with.solved()) << with.reason;
  EXPECT_EQ(with.cost, without.cost);
  EXPECT_EQ(with.path.segments().size(), without.path.segments().size());
}

}  // namespace
}  // namespace hypark
