#pragma once

#include <functional>
#include <vector>

#include "collision/lane_strip.h"
#include "core/path_metrics.h"

namespace hypark {

class CollisionWorld;
struct CostWeights;

/// How the car's exact footprint at a pose lies to the live lanes
/// (deepestReach over them).
using LaneReachFn = std::function<LaneReach(const Pose2&)>;

/// What the cost's world terms measure along a path: the clearance term's
/// distance to what the car must not touch and the live-lane term's reach
/// into lanes that traffic uses. Each left empty turns its term off; {} is
/// the cost without the world (a lower bound of the cost with it, which the
/// lazy searches charge an edge before it is checked).
struct CostWorld {
  ClearanceFn clearance{};
  LaneReachFn live_lanes{};
  /// The largest distance of a car point from the rear axle, when >= 0: it
  /// bounds how fast either measure can change along a segment, so samples
  /// that provably see no penalty are skipped (same value, fewer queries).
  double body_radius_m{-1.0};
};

/// The terms of `c` that need no collision check (the live lanes, with the
/// body radius): what the lazy searches charge a motion before it is
/// checked; the clearance term comes with the check. Measuring a lane's
/// reach is cheap, and a route through the traffic's lane then looks as
/// dear as it is before the search spends checks on it.
CostWorld withoutClearance(const CostWorld& c);

/// The cost world of planning in `world` with weights `w`: the world's
/// clearance when w.clearance_per_m > 0, the reach of the car's exact
/// footprint into `live_lanes` (copied, in the world's frame) when
/// w.live_lane_per_m > 0 and there are any, and the car's corner radius.
/// It refers to `world`, which must outlive it.
CostWorld costWorld(const CollisionWorld& world, const CostWeights& w, const std::vector<LaneStrip>& live_lanes = {});

}  // namespace hypark
