#pragma once

#include <string>
#include <vector>

#include "core/car_model.h"
#include "plan/trajectory.h"
#include "sumo/sumo_pose.h"
#include "sumo/sumo_session.h"

namespace hypark {

/// One simulation step of a driven trajectory: what hypark commanded and what
/// SUMO reports afterwards.
struct ExecutedStep {
  double t_s{0.0};  ///< simulation time after the step
  SumoPose commanded;
  SumoPose reported;
  double speed_mps{0.0};     ///< commanded |v|; SUMO's speed is never negative
  Gear gear{Gear::Forward};  ///< tracked by hypark
};

/// Drives `ego` along `trajectory` (rear-axle poses in network coordinates,
/// sampled at the simulation's step length), one trajectory point per step:
/// moveToXY with keepRoute 2 at the front-bumper pose and navigation angle
/// (exact, on or off any lane), speed mode 0 and setSpeed(|v|) so SUMO reports
/// the commanded speed. The first point is where the ego already is. Throws
/// SumoError when the step lengths differ or SUMO loses the vehicle.
std::vector<ExecutedStep> driveTrajectory(SumoSession& sumo, const std::string& ego, const Trajectory& trajectory,
                                          const CarModel& car);

}  // namespace hypark
