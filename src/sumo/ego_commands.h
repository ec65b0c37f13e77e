#pragma once

#include <string>
#include <vector>

#include "scenario/sumo_pose.h"

namespace hypark {

class SumoBridge;

/// What hypark tells SUMO about the ego in one step, exactly as a run and
/// its replay both send it.
struct EgoCommand {
  SumoPose front;         ///< moveToXY target (keepRoute 2)
  double speed_mps{0.0};  ///< setSpeed (|v|)
  double length_m{0.0};   ///< setLength when it differs from `current_length_m`
  bool resume{false};     ///< a parked ego is resumed first (it ignores moveToXY otherwise)
};

/// Sends `command` for vehicle `ego`: resume if asked, setLength if the length
/// changed (updating `current_length_m`), speed mode 0, moveToXY with keepRoute
/// 2 and setSpeed. Throws SumoError when SUMO refuses or the pose is not finite
/// (moveToXY with NaN would silently remove the vehicle).
void sendEgoCommand(SumoBridge& sumo, const std::string& ego, const EgoCommand& command, double& current_length_m);

/// Gives the ego back to SUMO's driver: the rest of `route` from the edge it
/// is on (moveToXY may have replaced its route), its vType `length_m`, speed
/// -1 and speed mode 31. Throws SumoError when SUMO refuses.
void handEgoBack(SumoBridge& sumo, const std::string& ego, const std::vector<std::string>& route, double length_m);

}  // namespace hypark
