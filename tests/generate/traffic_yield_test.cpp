// Parking in living traffic (issue 15) on generated scenarios, run in SUMO:
// the ego waits for a gap at the edge of the lane it has to enter, not in it,
// lets cars that pass before it swings out go by without stopping, and the
// run reports what the maneuver cost the traffic.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <pugixml.hpp>
#include <string>
#include <vector>

#include "generate/lot_generator.h"
#include "io/scenario_reader.h"
#include "sumo/scenario_run.h"
#include "support/scratch_dir.h"

namespace hypark {
namespace {

struct StepLog : RunObserver {
  std::vector<RunStep> steps;
  void onStep(const RunStep& s) override { steps.push_back(s); }
};

/// The roadside case: a 6.5 m slot between parked cars, 3.2 m lanes,
/// the ego stopping in lane 0, steady traffic in the adjacent lane.
LotFamilyParams street(const std::string& direction, double per_hour, std::uint64_t seed) {
  LotFamilyParams p;
  p.layout = "parallel";
  p.rows = 1;
  p.spaces_per_row = 6;
  p.space_width_m = 6.5;
  p.space_length_m = 2.4;
  p.aisle_width_m = 6.4;
  p.occupancy = 1.0;
  p.goal_space = 2;
  p.traffic_direction = direction;
  p.traffic_per_hour = per_hour;
  p.seed = seed;
  return p;
}

struct TrafficRun {
  RunOutcome outcome;
  std::vector<RunStep> steps;
  double lane_y_m{0.0}, lane_half_width_m{0.0};  // the traffic's lane (straight, along x)
};

TrafficRun runGenerated(const LotFamilyParams& p, const std::string& traffic_lane) {
  test::ScratchDir dir("traffic_yield");
  const GeneratedScenario g = generateLotScenario(p, dir.dir() + "/lot");
  TrafficRun run;
  pugi::xml_document net;
  EXPECT_TRUE(net.load_file((std::filesystem::path(g.dir) / "lot.net.xml").c_str()));
  const pugi::xml_node lane = net.select_node(("//lane[@id='" + traffic_lane + "']").c_str()).node();
  EXPECT_TRUE(lane) << traffic_lane;
  double y0 = 0, y1 = 0;
  EXPECT_EQ(std::sscanf(lane.attribute("shape").value(), "%*f,%lf %*f,%lf", &y0, &y1), 2);
  EXPECT_DOUBLE_EQ(y0, y1) << "the test reads a straight lane along x";
  run.lane_y_m = y0;
  run.lane_half_width_m = 0.5 * lane.attribute("width").as_double();
  StepLog log;
  run.outcome = runScenario(readScenarioFile(g.dir), {}, log);
  run.steps = std::move(log.steps);
  return run;
}

/// How far the footprint reaches across the line |y - lane_y| < half width (0: not at all).
double reachInto(const Footprint& f, double lane_y, double half_width) {
  double lo = f[0].y, hi = f[0].y;
  for (const Point2& q : f) lo = std::min(lo, q.y), hi = std::max(hi, q.y);
  return std::max(0.0, std::min(hi, lane_y + half_width) - std::max(lo, lane_y - half_width));
}

bool hasEvent(const std::vector<RunStep>& steps, const std::string& prefix) {
  for (const RunStep& s : steps)
    for (const std::string& e : s.events)
      if (e.rfind(prefix, 0) == 0) return true;
  return false;
}

TEST(TrafficYield, ParksBetweenSteadyTrafficAndWaitsOutsideTheLane) {
  const CarModel car;  // the generated ego's footprint is compared against the lane
  int held_steps = 0;
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    const TrafficRun run = runGenerated(street("same", 900, seed), "eastbound_1");
    EXPECT_EQ(run.outcome.status, RunStatus::Parked) << "seed " << seed << ": " << run.outcome.reason;
    EXPECT_EQ(run.outcome.collisions_hypark, 0) << "seed " << seed;
    EXPECT_EQ(run.outcome.collisions_sumo, 0) << "seed " << seed;
    bool passed_while_moving = false;
    for (const RunStep& s : run.steps) {
      if (s.sumo_driven) continue;
      const Footprint ego = car.footprint(s.reported);
      // Standing for the traffic, the ego keeps out of its lane.
      held_steps += s.holding;
      if (s.holding)
        EXPECT_LE(reachInto(ego, run.lane_y_m, run.lane_half_width_m), 1e-9)
            << "seed " << seed << ", t = " << s.t_s << ": holding with its body in the traffic's lane";
      // A car that passes close by while the ego drives on was no conflict:
      // it was past before the ego got there.
      if (s.speed_mps > 0.2)
        for (const NearbyVehicle& v : s.nearby)
          passed_while_moving = passed_while_moving || (v.speed_mps > 8.0 && footprintsOverlap(ego, v.footprint, 3.0));
    }
    EXPECT_TRUE(passed_while_moving) << "seed " << seed;
  }
  EXPECT_GT(held_steps, 50);  // it did wait for gaps, somewhere
}

TEST(TrafficYield, ParksAtTwelveHundredVehiclesAnHourInBothDirections) {
  for (const std::string direction : {"same", "opposite"}) {
    const TrafficRun run =
        runGenerated(street(direction, 1200, 3), direction == "same" ? "eastbound_1" : "westbound_0");
    EXPECT_EQ(run.outcome.status, RunStatus::Parked) << direction << ": " << run.outcome.reason;
    EXPECT_EQ(run.outcome.collisions_hypark + run.outcome.collisions_sumo, 0) << direction;
  }
}

TEST(TrafficYield, ReportsWhatTheManeuverCostsTheTraffic) {
  // No traffic, no cost.
  const TrafficRun empty = runGenerated(street("same", 0, 1), "eastbound_1");
  ASSERT_EQ(empty.outcome.status, RunStatus::Parked) << empty.outcome.reason;
  EXPECT_LT(empty.outcome.traffic_delay_s, 0.5);
  EXPECT_EQ(empty.outcome.vehicles_delayed, 0);
  EXPECT_EQ(empty.outcome.max_queue, 0);
  // On a one-way aisle the cars behind the ego wait while it turns in.
  LotFamilyParams lot;
  lot.traffic_per_hour = 600;
  lot.seed = 1;
  const TrafficRun aisle = runGenerated(lot, "aisle_0");
  ASSERT_EQ(aisle.outcome.status, RunStatus::Parked) << aisle.outcome.reason;
  EXPECT_GT(aisle.outcome.traffic_delay_s, 1.0);
  EXPECT_GE(aisle.outcome.vehicles_delayed, 1);
  EXPECT_GE(aisle.outcome.max_queue, 1);
  EXPECT_LE(aisle.outcome.vehicles_delayed, 10);  // 600 veh/h over a ~20 s maneuver
  // A driver made to stop for the ego lost time.
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    const TrafficRun run = runGenerated(street("same", 900, seed), "eastbound_1");
    if (hasEvent(run.steps, "hold_driver")) {
      EXPECT_GT(run.outcome.traffic_delay_s, 0.5) << "seed " << seed;
      EXPECT_GE(run.outcome.vehicles_delayed, 1) << "seed " << seed;
    }
  }
}

}  // namespace
}  // namespace hypark
