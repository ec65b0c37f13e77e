#include "sumo/ego_commands.h"

#include <libsumo/libsumo.h>

#include <algorithm>
#include <cmath>

#include "sumo/sumo_session.h"

namespace hypark {

void sendEgoCommand(const std::string& ego, const EgoCommand& c, double& current_length_m) {
  if (!std::isfinite(c.front.x) || !std::isfinite(c.front.y) || !std::isfinite(c.front.angle_deg) ||
      !std::isfinite(c.speed_mps))
    throw SumoError("refusing to send a non-finite pose or speed to SUMO (it would remove the vehicle)");
  try {
    if (c.resume) libsumo::Vehicle::resume(ego);
    if (std::abs(c.length_m - current_length_m) > 0.01) {
      libsumo::Vehicle::setLength(ego, c.length_m);
      current_length_m = c.length_m;
    }
    libsumo::Vehicle::setSpeedMode(ego, 0);
    libsumo::Vehicle::moveToXY(ego, "", -1, c.front.x, c.front.y, c.front.angle_deg, 2);
    libsumo::Vehicle::setSpeed(ego, c.speed_mps);
  } catch (const libsumo::TraCIException& e) {
    throw SumoError("SUMO refused to move \"" + ego + "\": " + e.what());
  }
}

void handEgoBack(const std::string& ego, const std::vector<std::string>& route, double length_m) {
  try {
    const std::string edge = libsumo::Vehicle::getRoadID(ego);
    const auto at = std::find(route.begin(), route.end(), edge);
    if (at != route.end()) libsumo::Vehicle::setRoute(ego, std::vector<std::string>(at, route.end()));
    libsumo::Vehicle::setLength(ego, length_m);
    libsumo::Vehicle::setSpeed(ego, -1);
    libsumo::Vehicle::setSpeedMode(ego, 31);
  } catch (const libsumo::TraCIException& e) {
    throw SumoError(std::string("SUMO refused to take the ego back: ") + e.what());
  }
}

}  // namespace hypark
