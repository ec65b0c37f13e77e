#pragma once

#include <functional>
#include <set>
#include <string>
#include <vector>

#include "collision/moving_vehicle.h"
#include "core/car_model.h"
#include "scenario/run_observer.h"
#include "scenario/scenario_spec.h"

namespace hypark {

class LaneStrips;
class SumoBridge;

/// A driver right behind the ego sees it only while SUMO maps it to the lane,
/// and keeps its gap to it as if it could only go forward. When the ego is
/// about to turn off the lane with its body still across it, or to back up,
/// that driver would drive into it or leave it no room: hypark holds such
/// drivers where they are (setSpeed 0, as a real one would wait) until the
/// ego is visible again or off the lanes, and records it in the step's
/// events ("hold_driver ID", "release_driver ID") for the replay.
class FollowerHolds {
 public:
  FollowerHolds(SumoBridge& sumo, const std::string& ego_id, const CarModel& car, const ExecutionSettings& execution,
                const LaneStrips& lanes);

  /// Before a step with the ego at `ego` (rear axle): holds the drivers
  /// following it when `needed` (it leaves SUMO's view or backs up) and those
  /// that can reach it while it stands invisible across a lane, lets them go
  /// when the ego is off the lanes or visible with no reversing left in
  /// `rest`; a held vehicle in `around` is predicted as braking.
  void update(std::vector<MovingVehicle>& around, bool needed, const Pose2& ego, const Path& rest, RunStep& step);
  /// Lets every held driver go (those still in the simulation), each an event in `events`.
  void releaseAll(std::vector<std::string>& events);

  /// A driver the ego, committed in its way, makes stop (as a real one
  /// seeing it would: braking at its own deceleration); it stays held until
  /// releaseYielding. Predicted as braking in `around` from then on.
  void holdYielding(const std::string& id, std::vector<MovingVehicle>& around, RunStep& step);
  /// Lets the drivers held by holdYielding go for which `clear` holds (they
  /// can no longer meet the ego), each an event in `events`.
  void releaseYielding(const std::function<bool(const std::string&)>& clear, std::vector<std::string>& events);
  const std::set<std::string>& yielding() const { return yielding_; }

  /// `v` predicted as braking to a stop at `decel_mps2` from now on.
  static void predictBraking(MovingVehicle& v, double decel_mps2);

  SumoBridge* sumo_;
  std::string ego_id_;
  const CarModel* car_;
  const ExecutionSettings* execution_;
  const LaneStrips* lanes_;
  std::set<std::string> held_;
  std::set<std::string> yielding_;
};

}  // namespace hypark
