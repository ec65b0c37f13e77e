#include "sumo/lot_run.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "generate/lot_generator.h"
#include "io/log_writer.h"
#include "io/run_log.h"
#include "io/scenario_reader.h"
#include "sumo/parking_area_xml.h"
#include "support/managed_lot.h"
#include "support/scratch_dir.h"
#include "support/shipped_scenario.h"

namespace hypark {
namespace {

using test::kFiveCars;
using test::ManagedLot;

struct LogObserver : RunObserver {
  LogWriter* log;
  explicit LogObserver(LogWriter* l) : log(l) {}
  void onSumoStart(const std::vector<std::string>& args) override {
    log->writeRunHeader({"test"}, "test", "test", ScenarioSpec{}, args);
  }
  void onVehicle(const std::string& id) override { log->setVehicle(id); }
  void onTakeOver(const TakeOver& t) override { log->writeTakeOver(t); }
  void onStep(const RunStep& s) override { log->writeStep(s); }
  void onOutcome(const RunOutcome& o) override { log->writeOutcome(o); }
};

/// Runs the lot with its log written to `log_path`.
LotOutcome runLogged(const ScenarioSpec& spec, const std::string& log_path) {
  LogWriter log(log_path);
  LogObserver observer(&log);
  const LotOutcome out = runLot(spec, RunOutputs{}, observer);
  log.finish();
  return out;
}

const LotManeuver* find(const LotOutcome& lot, const std::string& vehicle, const std::string& kind) {
  const auto it = std::find_if(lot.maneuvers.begin(), lot.maneuvers.end(),
                               [&](const LotManeuver& m) { return m.vehicle == vehicle && m.kind == kind; });
  return it == lot.maneuvers.end() ? nullptr : &*it;
}

// Every car with a stop in a managed row is driven by hypark: each arrival
// in and out, the car parked from the start out; the two that stay parked
// are left alone. The park-ins end in their lots, hypark's checker sees no
// car touch another or anything static, and the log holds each car's
// records apart.
TEST(LotRun, DrivesEveryCarOfTheManagedRowsInAndOut) {
  ManagedLot lot;
  const ScenarioSpec spec = readScenarioFile(lot.scenario);
  ASSERT_TRUE(spec.managesLot());
  const std::string log_path = lot.dir.path("lot.log");
  const LotOutcome out = runLogged(spec, log_path);
  EXPECT_EQ(out.status, RunStatus::Parked) << out.reason;
  for (const auto& [vehicle, kind] : std::vector<std::pair<std::string, std::string>>{{"arr_0", "park_in"},
                                                                                      {"arr_0", "park_out"},
                                                                                      {"arr_1", "park_in"},
                                                                                      {"arr_1", "park_out"},
                                                                                      {"parked_n1", "park_out"}})
    EXPECT_NE(find(out, vehicle, kind), nullptr) << vehicle << " " << kind;
  // SUMO ends parked_n1's stop at t = 40: hypark has it before that.
  const LotManeuver* n1 = find(out, "parked_n1", "park_out");
  ASSERT_NE(n1, nullptr);
  EXPECT_LT(n1->outcome.take_over_s, 40.0 - 1e-6);
  EXPECT_EQ(find(out, "parked_n0", "park_out"), nullptr);
  EXPECT_EQ(find(out, "parked_s0", "park_out"), nullptr);
  for (const std::string v : {"arr_0", "arr_1"}) {
    const LotManeuver* in = find(out, v, "park_in");
    ASSERT_NE(in, nullptr);
    EXPECT_GT(in->outcome.length_m, 5.0) << v;
    EXPECT_LT(in->outcome.final_pos_err_m, 0.05) << v;
  }
  for (const LotManeuver& m : out.maneuvers) EXPECT_EQ(m.outcome.collisions_hypark, 0) << m.vehicle << " " << m.kind;
  EXPECT_EQ(out.collisions_hypark, 0);

  const RunRecord record = readRunLog(log_path);
  EXPECT_TRUE(record.steps.empty());
  ASSERT_EQ(record.vehicles.size(), 3u);
  for (const VehicleRecord& v : record.vehicles) {
    const std::size_t maneuvers = std::count_if(out.maneuvers.begin(), out.maneuvers.end(),
                                                [&](const LotManeuver& m) { return m.vehicle == v.vehicle; });
    EXPECT_EQ(v.outcomes.size(), maneuvers) << v.vehicle;
    EXPECT_EQ(v.take_overs.size(), maneuvers) << v.vehicle;
    EXPECT_FALSE(v.steps.empty()) << v.vehicle;
  }
}

// arr_0 parks at x = 29.1 and leaves at t = 50.6 for the aisle 6 m further
// on, where a SUMO car stands from t = 45 to about 60: its first plans out
// fail (the goal is taken). It waits in its space, where it parked, and
// drives out once the aisle is free. (It used to be put at its exit goal
// while waiting, on top of the car standing there.)
TEST(LotRun, ACarWhoseWayOutIsTakenWaitsInItsSpace) {
  ManagedLot lot(R"(    <vehicle id="parked_n0" type="parked_car_large" route="aisle" depart="0.0" departPos="stop">
        <stop parkingArea="north_row" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="parked_n1" type="ego_car" route="aisle" depart="0.1" departPos="stop">
        <stop parkingArea="north_row" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="arr_0" type="ego_car" route="aisle" depart="2" departSpeed="3">
        <stop parkingArea="north_row" parking="true" duration="30"/>
    </vehicle>
    <vehicle id="blocker" type="traffic_car" route="aisle" depart="45" departPos="40" departSpeed="0">
        <stop lane="aisle_0" endPos="40.5" duration="14"/>
    </vehicle>
)");
  const ScenarioSpec spec = readScenarioFile(lot.scenario);
  const std::string log_path = lot.dir.path("lot.log");
  const LotOutcome out = runLogged(spec, log_path);
  const LotManeuver* in = find(out, "arr_0", "park_in");
  const LotManeuver* leaving = find(out, "arr_0", "park_out");
  ASSERT_NE(in, nullptr);
  ASSERT_NE(leaving, nullptr);
  EXPECT_EQ(leaving->outcome.status, RunStatus::Exited) << leaving->outcome.reason;
  EXPECT_GE(leaving->outcome.replans, 1) << "the way out was never taken: the test does not test the wait";
  EXPECT_EQ(out.collisions_hypark, 0);

  const RunRecord record = readRunLog(log_path);
  const auto car = std::find_if(record.vehicles.begin(), record.vehicles.end(),
                                [](const VehicleRecord& v) { return v.vehicle == "arr_0"; });
  ASSERT_NE(car, record.vehicles.end());
  ASSERT_EQ(car->take_overs.size(), 2u);
  const Pose2 parked = car->take_overs[1].start;
  // Every step between the take-over out and the first move: where it parked.
  for (const RunStep& s : car->steps) {
    if (s.t_s <= car->take_overs[1].t_s || s.sumo_driven) continue;
    if (std::hypot(s.reported.x - parked.x, s.reported.y - parked.y) > 0.05) break;  // driving out
    EXPECT_NEAR(s.commanded.x, parked.x, 0.05) << "t = " << s.t_s;
    EXPECT_NEAR(s.commanded.y, parked.y, 0.05) << "t = " << s.t_s;
  }
  // Driven out continuously: no step jumps further than a car drives in one.
  for (std::size_t i = 1; i < car->steps.size(); ++i) {
    const RunStep& a = car->steps[i - 1];
    const RunStep& b = car->steps[i];
    if (b.t_s <= car->take_overs[1].t_s || a.sumo_driven || b.sumo_driven || b.arrived) continue;
    EXPECT_LT(std::hypot(b.reported.x - a.reported.x, b.reported.y - a.reported.y), 1.0) << "t = " << b.t_s;
  }
}

// A generated angled lot at 120 arrivals per hour (400 s, seed 1): a car
// pulling in at the entrance had its body told to SUMO reaching back over
// the 0.1 m junction lane before the aisle, shortened as it turned, and SUMO
// aborted at t = 137.8 s (MSVehicle::getBackPositionOnLane, "invalid lane").
// Before that, cars SUMO parked aborted it as they left (see
// takeOverParked). The whole run now reaches its end.
TEST(LotRun, ABusyGeneratedAngledLotRunsToItsEnd) {
  test::ScratchDir dir("busy_angled_lot");
  LotFamilyParams p;
  p.layout = "angled";
  p.rows = 2;
  p.spaces_per_row = 20;
  p.occupancy = 0.5;
  p.maneuver = "whole_lot";
  p.traffic_per_hour = 60;
  p.arrivals_per_hour = 120;
  p.simulated_s = 400;
  p.mean_stay_s = 600;
  p.seed = 1;
  const GeneratedScenario lot = generateLotScenario(p, dir.path("lot"));
  const ScenarioSpec spec = readScenarioFile(lot.dir + "/scenario.pbtxt");
  RunObserver quiet;
  const LotOutcome out = runLot(spec, RunOutputs{}, quiet);
  EXPECT_EQ(out.status, RunStatus::Parked) << out.reason;
  EXPECT_GE(out.simulated_s, 400.0);
  EXPECT_GE(out.maneuvers.size(), 10u);
}

// A short row crowded at 120 arrivals an hour (seed 5 of the generator)
// brings two cars to wait for each other: a deadlock. The lot counts it,
// and the ring's latest arrival plans again, its next step saying so
// ("deadlock" and the ring, then "replan"). That the new plan gets both
// out is not promised: in this seed it does not (both end blocked).
TEST(LotRun, TwoCarsWaitingForEachOtherAreADeadlockTheLaterArrivalPlansAgain) {
  test::ScratchDir dir("deadlock_lot");
  LotFamilyParams p;
  p.layout = "perpendicular";
  p.rows = 1;
  p.spaces_per_row = 6;
  p.occupancy = 0.5;
  p.maneuver = "whole_lot";
  p.arrivals_per_hour = 120;
  p.simulated_s = 300;
  p.mean_stay_s = 60;
  p.seed = 5;
  const GeneratedScenario lot = generateLotScenario(p, dir.path("lot"));
  const ScenarioSpec spec = readScenarioFile(lot.dir + "/scenario.pbtxt");
  const std::string log = dir.path("lot.hlog");
  const LotOutcome out = runLogged(spec, log);
  ASSERT_GE(out.deadlocks, 1);
  const RunRecord rec = readRunLog(log);
  std::map<std::string, double> first_take_over;
  for (const VehicleRecord& car : rec.vehicles)
    if (!car.take_overs.empty()) first_take_over[car.vehicle] = car.take_overs.front().t_s;
  int breaks = 0;
  for (const VehicleRecord& car : rec.vehicles)
    for (const RunStep& step : car.steps)
      for (std::size_t i = 0; i < step.events.size(); ++i) {
        if (step.events[i].rfind("deadlock ", 0) != 0) continue;
        ++breaks;
        std::istringstream names(step.events[i].substr(9));
        std::vector<std::string> ring;
        for (std::string id; names >> id;) ring.push_back(id);
        ASSERT_GE(ring.size(), 2u) << step.events[i];
        EXPECT_NE(std::find(ring.begin(), ring.end(), car.vehicle), ring.end()) << step.events[i];
        for (const std::string& id : ring) {
          ASSERT_TRUE(first_take_over.count(id)) << id << " is no car of the lot";
          EXPECT_LE(first_take_over[id], first_take_over[car.vehicle]) << car.vehicle << " is not the latest arrival";
        }
        EXPECT_NE(std::find(step.events.begin() + static_cast<std::ptrdiff_t>(i), step.events.end(), "replan"),
                  step.events.end())
            << car.vehicle << " at t " << step.t_s;
      }
  // A car whose maneuver ends at that very replan records no more steps.
  EXPECT_GE(breaks, 1);
  EXPECT_LE(breaks, out.deadlocks);
}

// The scenario names a parking area the additional files do not have: one
// line naming it, before SUMO starts.
TEST(LotRun, UnknownManagedAreaIsBadInput) {
  ManagedLot lot;
  ScenarioSpec spec = readScenarioFile(lot.scenario);
  spec.managed_parking_areas.push_back("west_row");
  RunObserver quiet;
  try {
    runLot(spec, RunOutputs{}, quiet);
    FAIL() << "accepted an unknown parking area";
  } catch (const SumoInputError& e) {
    EXPECT_NE(std::string(e.what()).find("\"west_row\""), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("north_row"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hypark
