#include "sumo/trajectory_executor.h"

#include <libsumo/libsumo.h>

#include <algorithm>
#include <cmath>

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
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const TrajectoryPoint& p = pts[i];
    if (!std::isfinite(p.pose.x) || !std::isfinite(p.pose.y) || !std::isfinite(p.pose.theta))
      throw SumoError("refusing to send a non-finite pose to SUMO (it would remove the vehicle)");
    const SumoPose cmd = sumoFromRearAxle(p.pose, car);
    try {
      libsumo::Vehicle::setSpeedMode(ego, 0);
      libsumo::Vehicle::moveToXY(ego, "", -1, cmd.x, cmd.y, cmd.angle_deg, 2);
      libsumo::Vehicle::setSpeed(ego, p.speed_mps);
    } catch (const libsumo::TraCIException& e) {
      throw SumoError("SUMO refused to move '" + ego + "': " + e.what());
    }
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
