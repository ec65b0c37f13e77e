#include "plan/cost_world.h"

#include "collision/collision_world.h"
#include "plan/cost_model.h"

namespace hypark {

CostWorld withoutClearance(const CostWorld& c) {
  return CostWorld{.clearance = {}, .live_lanes = c.live_lanes, .body_radius_m = c.body_radius_m};
}

CostWorld costWorld(const CollisionWorld& world, const CostWeights& w, const std::vector<LaneStrip>& live_lanes) {
  CostWorld c;
  c.body_radius_m = world.car().maxCornerRadius_m();
  // The term is zero from the safe distance on: the exact figure only below it.
  if (w.clearance_per_m > 0)
    c.clearance = [&world, cap = w.safe_distance_m](const Pose2& p) { return world.clearanceBelow(p, cap); };
  if (w.live_lane_per_m > 0 && !live_lanes.empty())
    c.live_lanes = [lanes = LaneStripSet(live_lanes), car = world.car()](const Pose2& p) {
      const std::array<Point2, 4> f = car.footprint(p);
      return lanes.deepestReach(f);
    };
  return c;
}

}  // namespace hypark
