#pragma once

#include <string>
#include <vector>

#include "collision/moving_vehicle.h"
#include "plan/plan_problem.h"
#include "plan/plan_result.h"
#include "plan/planner_config.h"
#include "plan/trajectory.h"
#include "scenario/run_outcome.h"
#include "scenario/sumo_pose.h"

namespace hypark {

/// Another vehicle near the ego at one step.
struct NearbyVehicle {
  std::string id;
  Footprint footprint;
  double speed_mps{0.0};
};

/// One simulation step of a run, as hypark commanded it and SUMO reported it
/// back. Poses are rear-axle poses in network coordinates.
struct RunStep {
  double t_s{0.0};  ///< simulation time after the step
  Pose2 commanded;
  Pose2 reported;
  /// The same in SUMO's terms, exactly as sent and as read back.
  SumoPose commanded_sumo;
  SumoPose reported_sumo;
  /// The length SUMO was given for the ego this step (its extent along the lane).
  double sumo_length_m{0.0};
  /// SUMO's driver had the ego (after a hand-back): nothing was commanded.
  bool sumo_driven{false};
  /// The ego has left the simulation (it arrived): no reported pose.
  bool arrived{false};
  double speed_mps{0.0};  ///< commanded |v| (SUMO's speed is never negative)
  Gear gear{Gear::Forward};
  bool holding{false};  ///< held or braking for another vehicle
  std::vector<NearbyVehicle> nearby;
  std::vector<std::string> events;  ///< "yield <id>", "replan", "collision <id>", "sumo_collision <id>", ...
};

/// The moment hypark takes the ego over.
struct TakeOver {
  double t_s{0.0};
  CarModel car;  ///< from the ego's vType
  Pose2 start;   ///< rear axle
  SumoPose start_sumo;
  double speed_mps{0.0};
  bool was_parked{false};
  Pose2 goal;  ///< rear axle
  SumoPose goal_sumo;
  std::string goal_description;
};

/// What a run reports as it goes, in order: notes about its input, SUMO's
/// start, the take-over, the world and the plan (again after each replan),
/// the trajectory (again after each replan or re-timing), every step, then
/// the outcome. The log writer is one; tests use others. Callbacks run on
/// the simulation thread.
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  /// One line about input hypark cleaned instead of refusing it, before SUMO
  /// starts: "FILE: 3 repeated vertices dropped in 2 polygons".
  virtual void onInputNote(const std::string& /*note*/) {}
  /// The exact SUMO options the run started SUMO with.
  virtual void onSumoStart(const std::vector<std::string>& /*sumo_args*/) {}
  /// Whole-lot runs: the records that follow (take-over to outcome) are of
  /// this vehicle, until the next onVehicle.
  virtual void onVehicle(const std::string& /*vehicle_id*/) {}
  virtual void onTakeOver(const TakeOver& /*take_over*/) {}
  virtual void onWorld(double /*t_s*/, const WorldSpec& /*world*/) {}
  virtual void onPlan(double /*t_s*/, const PlanProblem& /*problem*/, const HybridConfig& /*config*/,
                      const PlanResult& /*result*/) {}
  virtual void onTrajectory(double /*t_s*/, const Trajectory& /*trajectory*/) {}
  virtual void onStep(const RunStep& /*step*/) {}
  virtual void onOutcome(const RunOutcome& /*outcome*/) {}
};

}  // namespace hypark
