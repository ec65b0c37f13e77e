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
  /// Obstacles that are not part of the lot's roadmap (its key): vehicles
  /// standing for now. The roadmap is built without them and the query
  /// checks every motion against them too (lazy obstacles, DESIGN.md
  /// "Roadmap reuse"), so a roadmap of the lot serves while they come and go.
  std::vector<Obstacle> lazy_obstacles{};
};

}  // namespace hypark
