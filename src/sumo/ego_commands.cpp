#include "sumo/ego_commands.h"

#include <algorithm>
#include <cmath>

#include "sumo/sumo_bridge.h"

namespace hypark {

void sendEgoCommand(SumoBridge& sumo, const std::string& ego, const EgoCommand& c, double& current_length_m) {
  if (!std::isfinite(c.front.x) || !std::isfinite(c.front.y) || !std::isfinite(c.front.angle_deg) ||
      !std::isfinite(c.speed_mps))
    throw SumoError("refusing to send a non-finite pose or speed to SUMO (it would remove the vehicle)");
  try {
    if (c.resume) sumo.resume(ego);
    if (std::abs(c.length_m - current_length_m) > 0.01) {
      sumo.setLength(ego, c.length_m);
      current_length_m = c.length_m;
    }
    sumo.setSpeedMode(ego, 0);
    sumo.moveToXY(ego, c.front);
    sumo.setSpeed(ego, c.speed_mps);
  } catch (const SumoCallError& e) {
    throw SumoError("SUMO refused to move \"" + ego + "\": " + e.what());
  }
}

void handEgoBack(SumoBridge& sumo, const std::string& ego, const std::vector<std::string>& route, double length_m) {
  try {
    const std::string edge = sumo.roadID(ego);
    const auto at = std::find(route.begin(), route.end(), edge);
    if (at != route.end()) sumo.setRoute(ego, std::vector<std::string>(at, route.end()));
    sumo.setLength(ego, length_m);
    sumo.setSpeed(ego, -1);
    sumo.setSpeedMode(ego, 31);
  } catch (const SumoCallError& e) {
    throw SumoError(std::string("SUMO refused to take the ego back: ") + e.what());
  }
}

}  // namespace hypark
