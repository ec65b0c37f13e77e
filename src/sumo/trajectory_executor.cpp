#include "sumo/trajectory_executor.h"

#include <libsumo/libsumo.h>

#include <algorithm>
#include <cmath>

#include "sumo/ego_commands.h"

namespace hypark {

std::vector<ExecutedStep> driveTrajectory(SumoSession& sumo, const std::string& ego, const Trajectory& trajectory,
                                          const CarModel& car) {
  const double dt = sumo.stepLength_s();
  const auto& pts = trajectory.points;
  for (std::size_t i = 1; i + 1 < pts.size(); ++i)
    if (std::abs(pts[i].t_s - pts[i - 1].t_s - dt) > 1e-9)
      throw SumoError("trajectory step " + std::to_string(pts[i].t_s - pts[i - 1].t_s) +
                      " s differs from the simulation's step length " + std::to_string(dt) + " s");
  std::vector<ExecutedStep> out;
  double length = car.length_m();  // the vType's: this executor leaves it alone
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const TrajectoryPoint& p = pts[i];
    const SumoPose cmd = sumoFromRearAxle(p.pose, car);
    sendEgoCommand(ego, {cmd, p.speed_mps, length, false}, length);
    sumo.step();
    const auto ids = libsumo::Vehicle::getIDList();
    if (std::find(ids.begin(), ids.end(), ego) == ids.end())
      throw SumoError("SUMO removed the vehicle '" + ego + "' at t = " + std::to_string(sumo.time_s()) + " s");
    const libsumo::TraCIPosition at = libsumo::Vehicle::getPosition(ego);
    out.push_back({sumo.time_s(), cmd, {at.x, at.y, libsumo::Vehicle::getAngle(ego)}, p.speed_mps, p.gear});
  }
  return out;
}

}  // namespace hypark
