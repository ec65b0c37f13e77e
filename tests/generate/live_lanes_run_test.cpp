// The live lanes of a real run: on the shipped street (sumo_scenarios/
// street_parallel: the ego stopped in the eastbound lane, traffic passing in
// the westbound one) the planner is given the westbound lane and nothing
// else, reports how deep its maneuver reaches into it (the path sampled every
// 5 cm), and with the live-lane term reaches less deep than without it.
#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "collision/lane_strip.h"
#include "io/scenario_reader.h"
#include "sumo/scenario_run.h"
#include "support/path_checker.h"
#include "support/shipped_scenario.h"

namespace hypark {
namespace {

/// Keeps the first plan and then asks the run to stop: the plan is what is under test.
struct FirstPlan : RunObserver {
  std::optional<PlanProblem> problem;
  PlanResult result;
  void onPlan(double, const PlanProblem& p, const HybridConfig&, const PlanResult& r) override {
    if (problem) return;
    problem = p;
    result = r;
  }
};

FirstPlan firstPlan(ScenarioSpec spec) {
  // Stopped at its first plan, SUMO would warn that the ego left while controlled.
  spec.sumo_args.insert(spec.sumo_args.end(), {"--no-warnings", "true"});
  FirstPlan plan;
  const RunStop stop{.check = [&plan]() -> std::string { return plan.problem ? "first plan seen" : ""; }};
  runScenario(spec, {}, plan, stop);
  return plan;
}

double intrusionOf(const FirstPlan& f) {
  return deepestIntrusionAlong_m(f.problem->live_lanes, f.problem->car, f.result.path, 0.05);
}

TEST(LiveLanesRun, OnTheStreetTheOncomingLaneIsPricedAndKeptOutOf) {
  ScenarioSpec spec = readScenarioFile(test::shippedScenario("street_parallel"));
  spec.planner.k = 1;  // plain C-PRM swings into the westbound lane without the term
  const FirstPlan with = firstPlan(spec);
  spec.planner.w_live_lane = 0.0;
  const FirstPlan without = firstPlan(spec);
  for (const FirstPlan* f : {&with, &without}) {
    ASSERT_TRUE(f->problem);
    ASSERT_TRUE(f->result.solved()) << f->result.reason;
    ASSERT_EQ(f->problem->live_lanes.size(), 1u);
    EXPECT_EQ(f->problem->live_lanes[0].id, "westbound_0");
    EXPECT_DOUBLE_EQ(f->problem->live_lanes[0].half_width_m, 1.6);
    const test::PathCheck check = test::checkPath(f->result.path, *f->problem);
    EXPECT_TRUE(check.ok) << check.failure;
    EXPECT_NEAR(f->result.metrics.live_lane_intrusion_m, intrusionOf(*f), 1e-9);
  }
  RecordProperty("live_lane_intrusion_m_with_term", std::to_string(intrusionOf(with)));
  RecordProperty("live_lane_intrusion_m_without_term", std::to_string(intrusionOf(without)));
  EXPECT_GT(intrusionOf(without), 1.0);
  EXPECT_LT(intrusionOf(with), intrusionOf(without) - 0.5);
}

}  // namespace
}  // namespace hypark
