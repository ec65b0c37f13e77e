// End-to-end runs of the shipped SUMO scenarios (sumo_scenarios/) through
// runScenario: each must finish its maneuver with the ego where it belongs,
// SUMO reporting exactly the commanded poses, no collision by either checker,
// and every planned path passing the independent path checker.
#include "sumo/scenario_run.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "generate/tpcap_scenario.h"
#include "io/scenario_reader.h"
#include "io/tpcap_reader.h"
#include "sumo/parking_area_xml.h"
#include "support/hypark_command.h"
#include "support/path_checker.h"
#include "support/tpcap_dir.h"

namespace hypark {
namespace {

/// Keeps what a run reports, and checks each plan as it comes.
struct Recorder : RunObserver {
  std::vector<RunStep> steps;
  std::vector<std::string> path_failures;
  int plans{0}, worlds{0}, trajectories{0};
  bool outcome_seen{false};
  void onWorld(double, const WorldSpec&) override { ++worlds; }
  void onPlan(double, const PlanProblem& problem, const HybridConfig&, const PlanResult& result) override {
    ++plans;
    if (!result.solved()) return;
    const test::PathCheck check = test::checkPath(result.path, problem);
    if (!check.ok) path_failures.push_back(check.failure);
  }
  void onTrajectory(double, const Trajectory&) override { ++trajectories; }
  void onStep(const RunStep& s) override { steps.push_back(s); }
  void onOutcome(const RunOutcome&) override { outcome_seen = true; }
};

std::string scenarioPath(const std::string& name) { return test::shippedScenario(name); }

void expectSuccessfulRun(const ScenarioSpec& spec, RunStatus expected, Recorder& rec, RunOutcome& out) {
  out = runScenario(spec, {}, rec);
  EXPECT_EQ(out.status, expected) << toString(out.status) << ": " << out.reason;
  EXPECT_LE(out.final_pos_err_m, 0.05);
  EXPECT_LE(out.final_heading_err_deg, 1.0);
  EXPECT_EQ(out.collisions_hypark, 0);
  EXPECT_EQ(out.collisions_sumo, 0);
  EXPECT_LE(out.max_command_err_m, 1e-6);
  EXPECT_GT(out.length_m, 0.0);
  EXPECT_GT(out.min_clearance_m, 0.0);
  EXPECT_TRUE(rec.outcome_seen);
  EXPECT_GE(rec.plans, 1);
  EXPECT_EQ(rec.worlds, rec.plans);
  EXPECT_TRUE(rec.path_failures.empty()) << rec.path_failures.front();
  ASSERT_FALSE(rec.steps.empty());
  // Steps after a hand-back are SUMO's driver's and are recorded, not commanded.
  EXPECT_EQ(std::count_if(rec.steps.begin(), rec.steps.end(), [](const RunStep& s) { return !s.sumo_driven; }),
            out.steps);
  for (const RunStep& s : rec.steps) {
    ASSERT_NEAR(s.reported.x, s.commanded.x, 1e-6) << "t = " << s.t_s;
    ASSERT_NEAR(s.reported.y, s.commanded.y, 1e-6) << "t = " << s.t_s;
    ASSERT_NEAR(std::remainder(s.reported.theta - s.commanded.theta, 2 * M_PI), 0.0, 1e-6) << "t = " << s.t_s;
  }
  // Consecutive commands never jump: at most one step of the speed limit apart.
  for (std::size_t i = 1; i < rec.steps.size(); ++i) {
    if (rec.steps[i].sumo_driven) continue;
    const double d = std::hypot(rec.steps[i].commanded.x - rec.steps[i - 1].commanded.x,
                                rec.steps[i].commanded.y - rec.steps[i - 1].commanded.y);
    ASSERT_LE(d, spec.execution.limits.forward_speed_mps * 0.1 + 1e-6) << "t = " << rec.steps[i].t_s;
  }
}

struct ShippedScenario {
  std::string path;
  RunStatus expected;
};

class ShippedScenarioRun : public ::testing::TestWithParam<ShippedScenario> {};

TEST_P(ShippedScenarioRun, FinishesWithoutCollisionAndExactPoses) {
  const ScenarioSpec spec = readScenarioFile(scenarioPath(GetParam().path));
  Recorder rec;
  RunOutcome out;
  expectSuccessfulRun(spec, GetParam().expected, rec, out);
}

INSTANTIATE_TEST_SUITE_P(SumoScenarios, ShippedScenarioRun,
                         ::testing::Values(ShippedScenario{"perpendicular_lot", RunStatus::Parked},
                                           ShippedScenario{"perpendicular_lot/forward_in.pbtxt", RunStatus::Parked},
                                           ShippedScenario{"street_parallel", RunStatus::Parked},
                                           ShippedScenario{"angled_lot", RunStatus::Parked},
                                           ShippedScenario{"garage", RunStatus::Exited}),
                         [](const auto& info) {
                           std::string n = info.param.path;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

TEST(ScenarioRun, TheEgoYieldsToOncomingTrafficAndStillParks) {
  // Without the live-lane term the plain C-PRM maneuver (k = 1, seed 1)
  // swings deep into the westbound lane, where a car comes every 10 s and
  // does not see the ego.
  ScenarioSpec spec = readScenarioFile(scenarioPath("street_parallel"));
  spec.planner.k = 1;
  spec.planner.w_live_lane = 0.0;
  Recorder rec;
  RunOutcome out;
  expectSuccessfulRun(spec, RunStatus::Parked, rec, out);
  EXPECT_GT(out.yield_s, 0.0);
  bool yielded = false, oncoming = false;
  for (const RunStep& s : rec.steps) {
    yielded = yielded || s.holding;
    for (const NearbyVehicle& v : s.nearby)
      oncoming = oncoming || (v.id.rfind("westbound_traffic", 0) == 0 && v.speed_mps > 5.0);
  }
  EXPECT_TRUE(yielded);
  EXPECT_TRUE(oncoming);
}

TEST(ScenarioRun, TheLiveLaneTermKeepsTheManeuverOutOfTheOncomingLane) {
  // The same street and plan with the planner's default live-lane price: the
  // maneuver stays (nearly) in the ego's own lane and the kerb side, so the
  // oncoming traffic loses less time.
  ScenarioSpec spec = readScenarioFile(scenarioPath("street_parallel"));
  spec.planner.k = 1;
  Recorder priced_rec, free_rec;
  RunOutcome priced, free;
  expectSuccessfulRun(spec, RunStatus::Parked, priced_rec, priced);
  spec.planner.w_live_lane = 0.0;
  expectSuccessfulRun(spec, RunStatus::Parked, free_rec, free);
  EXPECT_GT(free.live_lane_intrusion_m, 0.5);
  EXPECT_LT(priced.live_lane_intrusion_m, 0.5 * free.live_lane_intrusion_m);
  EXPECT_LT(priced.live_lane_s, free.live_lane_s);
  EXPECT_LT(priced.traffic_delay_s, free.traffic_delay_s);
}

TEST(ScenarioRun, ADriverBehindTheEgoIsHeldWhileTheEgoTurnsOffItsLane) {
  // In the perpendicular lot a car comes down the aisle behind the ego; SUMO's
  // driver would run into the ego once it is off the lane, so hypark holds it.
  const ScenarioSpec spec = readScenarioFile(scenarioPath("perpendicular_lot"));
  Recorder rec;
  RunOutcome out;
  expectSuccessfulRun(spec, RunStatus::Parked, rec, out);
  bool held = false, released = false;
  for (const RunStep& s : rec.steps)
    for (const std::string& e : s.events) {
      held = held || e == "hold_driver through_1";
      released = released || e == "release_driver through_1";
    }
  EXPECT_TRUE(held);
  EXPECT_TRUE(released);
}

TEST(ScenarioRun, ConvertedTpcapCaseRunsInSumo) {
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("hypark_tpcap_run_" + std::to_string(::getpid()))).string();
  const TpcapScenarioFiles files = writeTpcapScenario(readTpcapFile(test::tpcapCase(1)), dir);
  const ScenarioSpec spec = readScenarioFile(files.dir);
  Recorder rec;
  RunOutcome out;
  expectSuccessfulRun(spec, RunStatus::Parked, rec, out);
  std::filesystem::remove_all(dir);
}

TEST(ScenarioRun, SameSeedSameRun) {
  const ScenarioSpec spec = readScenarioFile(scenarioPath("angled_lot"));
  Recorder a, b;
  const RunOutcome ra = runScenario(spec, {}, a), rb = runScenario(spec, {}, b);
  EXPECT_EQ(ra.length_m, rb.length_m);
  EXPECT_EQ(ra.maneuver_s, rb.maneuver_s);
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (std::size_t i = 0; i < a.steps.size(); ++i) {
    ASSERT_EQ(a.steps[i].reported.x, b.steps[i].reported.x);
    ASSERT_EQ(a.steps[i].reported.y, b.steps[i].reported.y);
  }
}

TEST(ScenarioRun, AnOccupiedGoalSpaceIsNoPlanNamingTheCar) {
  ScenarioSpec spec = readScenarioFile(scenarioPath("perpendicular_lot"));
  spec.goal = ParkInGoal{"north_row", 0};  // lots are filled in order: lot 0 is taken
  Recorder rec;
  const RunOutcome out = runScenario(spec, {}, rec);
  EXPECT_EQ(out.status, RunStatus::NoPlan);
  EXPECT_NE(out.reason.find("occupied by"), std::string::npos) << out.reason;
}

TEST(ScenarioRun, UnknownIdsAreInputErrors) {
  ScenarioSpec spec = readScenarioFile(scenarioPath("perpendicular_lot"));
  Recorder rec;
  ScenarioSpec bad = spec;
  bad.ego = "nobody";
  EXPECT_THROW(runScenario(bad, {}, rec), SumoInputError);
  bad = spec;
  bad.goal = ParkInGoal{"no_such_area", 0};
  EXPECT_THROW(runScenario(bad, {}, rec), SumoInputError);
  bad = spec;
  bad.goal = ParkInGoal{"north_row", 99};
  EXPECT_THROW(runScenario(bad, {}, rec), SumoInputError);
  bad = spec;
  bad.goal = ExitToLane{"no_such_lane_0", 5.0};
  EXPECT_THROW(runScenario(bad, {}, rec), SumoInputError);
}

}  // namespace
}  // namespace hypark
