#pragma once

#include <string>
#include <vector>

#include "collision/lane_strip.h"
#include "collision/obstacle.h"
#include "core/car_model.h"

namespace hypark {

/// A single planning query: car, start, goal and the static world.
struct PlanProblem {
  std::string name;
  CarModel car;
  Pose2 start;
  Pose2 goal;
  WorldSpec world;
  /// Lanes other vehicles use (hypark run: those near the ego but its own,
  /// from the SUMO network). The car may drive over them, at the cost's
  /// live-lane price (CostWeights::live_lane_per_m); none by default.
  std::vector<LaneStrip> live_lanes{};
};

}  // namespace hypark
