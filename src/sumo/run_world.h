#pragma once

#include <memory>
#include <set>
#include <string>
#include <vector>

#include "collision/collision_world.h"
#include "collision/lane_strip.h"
#include "collision/obstacle.h"

namespace hypark {

/// The world of the latest plan: what the planner was given (every vehicle
/// standing then, the lanes closed by followers) and what the executor
/// checks the driven poses against (only what cannot move: parked cars,
/// polygons, the boundary).
struct RunWorld {
  WorldSpec planned;
  std::unique_ptr<CollisionWorld> checker;
  /// The parked cars in `checker`: the executor does not watch them as traffic.
  std::set<std::string> static_ids;
  /// The lanes other vehicles use near the ego (liveLanesNear), as the
  /// planner priced them: deepestIntrusion_m(live_lanes, footprint) is how far
  /// a driven pose reaches into the traffic's way.
  std::vector<LaneStrip> live_lanes;
};

}  // namespace hypark
