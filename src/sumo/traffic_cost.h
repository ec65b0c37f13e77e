#pragma once

#include <map>
#include <string>
#include <vector>

#include "collision/moving_vehicle.h"
#include "scenario/run_outcome.h"

namespace hypark {

class SumoBridge;

/// What the ego's maneuver costs the other vehicles, the figures a traffic
/// engineer judges a parking layout by: the time they lose near the ego
/// against their free-flow speed (SUMO's own time loss, counted while they
/// are within sight of the ego), how many lose at least kDelayedVehicle_s,
/// and the longest queue standing behind it.
class TrafficCostTally {
 public:
  /// After each step with the ego at `ego` (its footprint's centre) and the
  /// vehicles `around` it (the parked ones left out).
  void afterStep(const SumoBridge& sumo, const Point2& ego, const std::vector<MovingVehicle>& around);
  /// Writes the figures so far into `outcome`.
  void writeTo(RunOutcome& outcome) const;

 private:
  struct Seen {
    double loss_s{0.0};  // its time loss as of the last step it was near
    int step{-1};        // that step (-1: never, so a first sighting counts nothing)
  };
  std::map<std::string, Seen> last_seen_;
  std::map<std::string, double> delay_s_;  // what each lost while near
  int step_{0};
  int max_queue_{0};
};

}  // namespace hypark
