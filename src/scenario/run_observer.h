#pragma once

#include <string>
#include <vector>

#include "collision/moving_vehicle.h"
#include "plan/plan_problem.h"
#include "plan/plan_result.h"
#include "plan/planner_config.h"
#include "plan/trajectory.h"
#include "scenario/run_outcome.h"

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
  double speed_mps{0.0};  ///< commanded |v| (SUMO's speed is never negative)
  Gear gear{Gear::Forward};
  bool holding{false};    ///< held or braking for another vehicle
  std::vector<NearbyVehicle> nearby;
  std::vector<std::string> events;  ///< "yield <id>", "replan", "collision <id>", "sumo_collision <id>", ...
};

/// What a run reports as it goes, in order: the world and the plan (again
/// after each replan), the trajectory, every step, then the outcome. The log
/// writer is one; tests use others. Callbacks run on the simulation thread.
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void onWorld(double /*t_s*/, const WorldSpec& /*world*/) {}
  virtual void onPlan(double /*t_s*/, const PlanProblem& /*problem*/, const HybridConfig& /*config*/,
                      const PlanResult& /*result*/) {}
  virtual void onTrajectory(double /*t_s*/, const Trajectory& /*trajectory*/) {}
  virtual void onStep(const RunStep& /*step*/) {}
  virtual void onOutcome(const RunOutcome& /*outcome*/) {}
};

}  // namespace hypark
