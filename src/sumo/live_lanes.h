#pragma once

#include <set>
#include <string>
#include <vector>

#include "collision/lane_strip.h"

namespace hypark {

class SumoBridge;

/// The lanes the ego itself drives on: `lanes` (the lane SUMO has it on at
/// the take-over, an exit goal's lane; "" is skipped) and the internal
/// junction lanes that carry any of them on across a junction, up to the
/// next normal lane. Throws SumoCallError for a lane the network does not have.
std::set<std::string> egoOwnLanes(const SumoBridge& sumo, const std::vector<std::string>& lanes);

/// The live lanes near the ego, the ones the planner prices
/// (PlanProblem::live_lanes): every lane of the running network that a
/// passenger car may use (SUMO's lane permissions) and whose centreline comes
/// within `radius_m` of `centre`, except `own_lanes`, as LaneStrips with
/// SUMO's lane id, shape and half its width, in SUMO's order.
///
/// Internal junction lanes count: traffic crosses a junction on them, and a
/// maneuver that sweeps into the junction is in its way. Those that merely
/// continue the ego's own lane are the ego's (egoOwnLanes). The executor can
/// measure what a driven pose reaches into them with deepestIntrusion_m.
std::vector<LaneStrip> liveLanesNear(const SumoBridge& sumo, const Point2& centre, double radius_m,
                                     const std::set<std::string>& own_lanes);

}  // namespace hypark
