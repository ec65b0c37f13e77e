#include "sumo/take_over.h"

#include <algorithm>
#include <cmath>

#include "core/number_format.h"
#include "sumo/ego_car.h"
#include "sumo/sumo_bridge.h"
#include "sumo/world_extraction.h"

namespace hypark {

std::optional<std::string> waitForTakeOver(RunStepper& stepper, const ScenarioSpec& spec,
                                           const std::vector<RouteVehicle>& vehicles) {
  const SumoBridge& sumo = stepper.sumo();
  const auto ego =
      std::find_if(vehicles.begin(), vehicles.end(), [&](const RouteVehicle& v) { return v.id == spec.ego; });
  const double due = spec.take_over_at_s.value_or(std::isfinite(ego->depart_s) ? ego->depart_s : 0.0);
  const double deadline = due + spec.execution.parked_wait_s;
  const double end_s = sumo.endTime_s();
  while (!(sumo.hasVehicle(spec.ego) && sumo.time_s() >= (spec.take_over_at_s ? *spec.take_over_at_s - 1e-9 : 0.0))) {
    // SUMO would step on past its end time; the run must not.
    if (end_s > 0 && sumo.time_s() + sumo.stepLength_s() > end_s + 1e-9)
      return "the ego \"" + spec.ego + "\" never appeared before the end (t = " + shortestNumber(end_s) +
             " s, SUMO's end time; " +
             (spec.take_over_at_s            ? "take_over_at_s is " + shortestNumber(*spec.take_over_at_s) + " s"
              : std::isfinite(ego->depart_s) ? "it departs at t = " + shortestNumber(ego->depart_s) + " s"
                                             : "it had not departed") +
             ")";
    if (sumo.time_s() > deadline)
      return "the ego \"" + spec.ego + "\" did not appear in the simulation by t = " + std::to_string(sumo.time_s()) +
             " s";
    stepper.step();
  }
  return std::nullopt;
}

std::optional<std::string> waitForParkedCars(RunStepper& stepper, const ScenarioSpec& spec,
                                             const std::vector<RouteVehicle>& vehicles) {
  const SumoBridge& sumo = stepper.sumo();
  const double now = sumo.time_s(), deadline = now + spec.execution.parked_wait_s;
  std::vector<std::string> expected;
  for (const RouteVehicle& v : vehicles)
    if (!v.parks_at.empty() && v.id != spec.ego && v.depart_s <= now + 1e-9 && v.parked_until_s > now + 1.0)
      expected.push_back(v.id);
  for (;;) {
    std::vector<std::string> missing;
    for (const std::string& id : expected)
      if (!sumo.isParked(id)) missing.push_back(id);
    if (missing.empty()) return std::nullopt;
    if (sumo.time_s() > deadline) {
      std::string list;
      for (const std::string& id : missing) list += (list.empty() ? "" : ", ") + id;
      return "parked cars did not reach their spaces within " + std::to_string(spec.execution.parked_wait_s) +
             " s: " + list;
    }
    // The ego waits with the rest: hypark has not taken it over yet.
    stepper.step();
    if (!sumo.hasVehicle(spec.ego)) return "SUMO removed the ego \"" + spec.ego + "\" before the take-over";
  }
}

const Obstacle* carCovering(const std::vector<Obstacle>& obstacles, const Footprint& lot) {
  const auto taken = std::find_if(obstacles.begin(), obstacles.end(), [&](const Obstacle& ob) {
    return ob.kind == ObstacleKind::Car && ob.points.size() == 4 &&
           footprintsOverlap(lot, {ob.points[0], ob.points[1], ob.points[2], ob.points[3]});
  });
  return taken == obstacles.end() ? nullptr : &*taken;
}

ScenarioGoal chooseGoal(const SumoBridge& sumo, const ScenarioSpec& spec, const std::vector<ParkingAreaXml>& areas,
                        const CarModel& car) {
  const auto* g = std::get_if<ParkInGoal>(&spec.goal);
  if (!g || g->space_index >= 0) return spec.goal;
  // "Any lot": the first one, in SUMO's order, that no standing car covers.
  ParkInGoal probe{g->parking_area, 0};
  const ParkingAreaXml& area = findParkingLot(probe, areas);
  WorldExtractionOptions o;
  o.ego_id = spec.ego;
  const WorldSpec now = extractWorld(sumo, o);
  const LaneGeometry lane = laneGeometry(sumo, area.lane);
  std::string occupants;
  for (int i = 0; i < area.lotCount(); ++i) {
    const Footprint lot = car.footprint(rearAxleFromSumo(parkedFrontPose(area, i, lane), car));
    const Obstacle* taken = carCovering(now.obstacles, lot);
    if (!taken) return ParkInGoal{g->parking_area, i};
    occupants += (occupants.empty() ? "" : ", ") + std::to_string(i) + " by \"" + taken->id + "\"";
  }
  throw GoalOccupied{"parking area \"" + g->parking_area + "\" has no free lot: " +
                     (occupants.empty() ? std::string("it has no lots") : "occupied are lot " + occupants)};
}

TakenOverEgo takeOverEgo(const SumoBridge& sumo, const ScenarioSpec& spec, const std::vector<ParkingAreaXml>& areas,
                         const std::map<std::string, double>& desired_max_speeds) {
  TakenOverEgo ego;
  ego.car = egoCarModel(sumo, spec.ego);
  ego.goal = resolveGoal(sumo, chooseGoal(sumo, spec, areas, ego.car), areas, ego.car);
  ego.was_parked = sumo.isParked(spec.ego);
  ego.route = sumo.route(spec.ego);
  ego.lane_id = sumo.laneID(spec.ego);
  ego.start_sumo = sumo.pose(spec.ego);
  ego.start = rearAxleFromSumo(ego.start_sumo, ego.car);
  ego.speed_mps = ego.was_parked ? 0.0 : sumo.speed(spec.ego);
  // The limits are the rear axle's, but SUMO judges the bumper, which moves
  // faster in a turn: its speed is capped too.
  ego.limits = spec.execution.limits;
  ego.limits.tracked_point_m = ego.car.wheelbase_m + ego.car.front_overhang_m;
  ego.limits.tracked_speed_mps = egoMaxSpeed_mps(sumo, spec.ego, desired_max_speeds);
  return ego;
}

}  // namespace hypark
