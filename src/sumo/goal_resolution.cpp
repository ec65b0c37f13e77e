#include "sumo/goal_resolution.h"

#include <algorithm>
#include <sstream>

#include "collision/obstacle.h"
#include "core/number_format.h"
#include "sumo/sumo_bridge.h"

namespace hypark {

namespace {

/// A goal pose farther than this outside everything the scene holds is a
/// typing error (a wrong frame, a lost digit), not a place to plan to.
constexpr double kFarGoalMargin_m = 200.0;

/// The box around the network, every polygon and every parking space.
Bounds sceneBounds(const SumoBridge& sumo, const std::vector<ParkingAreaXml>& areas) {
  std::vector<Point2> points = sumo.netBoundary();
  for (const std::string& id : sumo.polygonIDs())
    for (const Point2& p : sumo.polygonShape(id)) points.push_back(p);
  for (const ParkingAreaXml& a : areas)
    for (const ParkingSpaceXml& sp : a.spaces) points.push_back({sp.x, sp.y});
  Bounds b{points.at(0).x, points.at(0).y, points.at(0).x, points.at(0).y};
  for (const Point2& p : points)
    b = {std::min(b.min_x, p.x), std::min(b.min_y, p.y), std::max(b.max_x, p.x), std::max(b.max_y, p.y)};
  return b;
}

void checkGoalPoseNearTheScene(const SumoBridge& sumo, const GoalPose& g, const std::vector<ParkingAreaXml>& areas) {
  const Bounds b = sceneBounds(sumo, areas);
  const double beyond_m = std::max({b.min_x - g.x, g.x - b.max_x, b.min_y - g.y, g.y - b.max_y});
  if (beyond_m > kFarGoalMargin_m)
    throw SumoInputError("goal_pose (" + shortestNumber(g.x) + ", " + shortestNumber(g.y) + ") lies " +
                         fixedNumber(beyond_m, 0) + " m outside the network and its obstacles (x " +
                         fixedNumber(b.min_x, 1) + " to " + fixedNumber(b.max_x, 1) + ", y " + fixedNumber(b.min_y, 1) +
                         " to " + fixedNumber(b.max_y, 1) + "); at most " + shortestNumber(kFarGoalMargin_m) +
                         " m beyond is accepted (net coordinates expected)");
}

}  // namespace

LaneGeometry laneGeometry(const SumoBridge& sumo, const std::string& lane_id) {
  const auto lanes = sumo.laneIDs();
  if (std::find(lanes.begin(), lanes.end(), lane_id) == lanes.end())
    throw SumoInputError("unknown lane \"" + lane_id + "\": the network has no lane with that id");
  LaneGeometry g;
  g.shape = sumo.laneShape(lane_id);
  g.width_m = sumo.laneWidth(lane_id);
  return g;
}

const ParkingAreaXml& findParkingLot(const ParkInGoal& goal, const std::vector<ParkingAreaXml>& areas) {
  const auto it =
      std::find_if(areas.begin(), areas.end(), [&](const ParkingAreaXml& a) { return a.id == goal.parking_area; });
  if (it == areas.end()) {
    std::ostringstream known;
    for (std::size_t i = 0; i < areas.size(); ++i) known << (i ? ", " : "") << areas[i].id;
    throw SumoInputError("unknown parking area \"" + goal.parking_area + "\" (the additional files define: " +
                         (areas.empty() ? std::string("none") : known.str()) + ")");
  }
  if (goal.space_index < 0 || goal.space_index >= it->lotCount())
    throw SumoInputError("parking area \"" + goal.parking_area + "\" has " + std::to_string(it->lotCount()) +
                         " lots (0.." + std::to_string(it->lotCount() - 1) + "); space index " +
                         std::to_string(goal.space_index) + " does not exist");
  return *it;
}

ResolvedGoal resolveGoal(const SumoBridge& sumo, const ScenarioGoal& goal, const std::vector<ParkingAreaXml>& areas,
                         const CarModel& car) {
  ResolvedGoal r;
  if (const auto* g = std::get_if<ParkInGoal>(&goal)) {
    const ParkingAreaXml& area = findParkingLot(*g, areas);
    r.front = parkedFrontPose(area, g->space_index, laneGeometry(sumo, area.lane));
    r.description = g->parking_area + ":" + std::to_string(g->space_index);
  } else if (const auto* g = std::get_if<GoalPose>(&goal)) {
    checkGoalPoseNearTheScene(sumo, *g, areas);
    r.front = {g->x, g->y, g->angle_deg};
    r.description = "pose";
  } else if (const auto* g = std::get_if<ExitToLane>(&goal)) {
    const LaneGeometry lane = laneGeometry(sumo, g->lane);
    if (g->pos_m > lane.length())
      throw SumoInputError("exit_to position " + std::to_string(g->pos_m) + " m is beyond the end of lane \"" +
                           g->lane + "\" (" + std::to_string(lane.length()) + " m long)");
    const LanePoint at = lane.at(g->pos_m);
    r.front = {at.point.x, at.point.y, navigationFromMathHeading(at.theta)};
    r.description = "lane " + g->lane + " at " + std::to_string(g->pos_m) + " m";
  } else {
    throw SumoInputError("the scenario has no goal");
  }
  r.rear_axle = rearAxleFromSumo(r.front, car);
  return r;
}

}  // namespace hypark
