#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "collision/obstacle.h"
#include "core/car_model.h"
#include "plan/trajectory.h"
#include "scenario/scenario_spec.h"
#include "sumo/goal_resolution.h"
#include "sumo/run_stop.h"
#include "sumo/scenario_files.h"

namespace hypark {

/// The ego as hypark takes it over from SUMO.
struct TakenOverEgo {
  CarModel car;
  ResolvedGoal goal;
  bool was_parked{false};          ///< it starts in a parking stop (park out): resumed at the first command
  std::vector<std::string> route;  ///< SUMO's route at the take-over, for the hand-back
  std::string lane_id;             ///< the lane SUMO has it on at the take-over, "" when parked
  Pose2 start;                     ///< rear axle
  SumoPose start_sumo;             ///< front bumper, as SUMO reports it
  double speed_mps{0.0};           ///< 0 when parked
  /// What its trajectories are driven with: the scenario's limits, and its
  /// front bumper (the point moveToXY places, whose speed SUMO checks) held
  /// to the speed SUMO checks it against (egoMaxSpeed_mps).
  TrajectoryLimits limits;
};

/// Steps until the ego is in the simulation at the take-over time (the
/// scenario's, or its departure): "" or why the run cannot go on (it did not
/// appear within the parked-car wait).
std::optional<std::string> waitForTakeOver(RunStepper& stepper, const ScenarioSpec& spec,
                                           const std::vector<RouteVehicle>& vehicles);

/// Steps until every route vehicle whose first stop parks, that has departed
/// and still stands there a second from now, reports the parking stop state
/// (inserted cars spend a step on the lane first): "" or why the run cannot
/// go on (they did not within the wait; SUMO removed the ego meanwhile).
std::optional<std::string> waitForParkedCars(RunStepper& stepper, const ScenarioSpec& spec,
                                             const std::vector<RouteVehicle>& vehicles);

/// The standing car (a four-corner Car obstacle) that covers `lot`, null
/// for none: whether a lot is free, for choosing one and for planning into it.
const Obstacle* carCovering(const std::vector<Obstacle>& obstacles, const Footprint& lot);

/// The goal cannot be had: every lot of the park-in area is occupied. Like
/// an occupied `AREA:INDEX`, the run's outcome is no_plan (exit 2), not bad input.
struct GoalOccupied {
  std::string reason;  ///< names the area and each lot's occupant
};

/// The park-in goal with "any lot" (space index < 0) made concrete: the
/// first lot, in SUMO's order, that no standing car covers now. Other goals
/// as given. Throws GoalOccupied when every lot is taken.
ScenarioGoal chooseGoal(const SumoBridge& sumo, const ScenarioSpec& spec, const std::vector<ParkingAreaXml>& areas,
                        const CarModel& car);

/// Reads the ego from the running simulation at the take-over: its car
/// model and speed limit (from its vType, `desired_max_speeds` giving the
/// vTypes' desiredMaxSpeed, see egoMaxSpeed_mps), the goal as a pose, whether
/// it is parked, its route, pose and speed. Throws SumoInputError for a bad
/// vType param or goal.
TakenOverEgo takeOverEgo(const SumoBridge& sumo, const ScenarioSpec& spec, const std::vector<ParkingAreaXml>& areas,
                         const std::map<std::string, double>& desired_max_speeds);

}  // namespace hypark
