#include "sumo/live_lanes.h"

#include <algorithm>
#include <cmath>

#include "core/polygon.h"
#include "sumo/sumo_bridge.h"

namespace hypark {

namespace {

bool isInternal(const std::string& lane_id) { return !lane_id.empty() && lane_id.front() == ':'; }

double pointSegmentDistance(const Point2& p, const Point2& a, const Point2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  const double t = len2 > 0.0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy);
}

bool comesWithin(const std::vector<Point2>& line, const Point2& centre, double radius_m) {
  for (std::size_t i = 1; i < line.size(); ++i)
    if (pointSegmentDistance(centre, line[i - 1], line[i]) <= radius_m) return true;
  return false;
}

bool passengerCarsMayUse(const SumoBridge& sumo, const std::string& lane_id) {
  const std::vector<std::string> allowed = sumo.laneAllowed(lane_id);
  return allowed.empty() || std::find(allowed.begin(), allowed.end(), "passenger") != allowed.end();
}

}  // namespace

std::set<std::string> egoOwnLanes(const SumoBridge& sumo, const std::vector<std::string>& lanes) {
  std::set<std::string> own;
  std::vector<std::string> open;
  for (const std::string& l : lanes)
    if (!l.empty() && own.insert(l).second) open.push_back(l);
  // Across a junction: a normal lane's links name the internal lane they
  // take; an internal lane (a left turn waits halfway on a second one) links
  // to the next lane, internal or not. Stop at the first normal lane.
  while (!open.empty()) {
    const std::string lane = open.back();
    open.pop_back();
    for (const SumoLaneLink& link : sumo.laneLinks(lane))
      for (const std::string& next : {link.internal, link.to_lane})
        if (isInternal(next) && own.insert(next).second) open.push_back(next);
  }
  return own;
}

std::vector<LaneStrip> liveLanesNear(const SumoBridge& sumo, const Point2& centre, double radius_m,
                                     const std::set<std::string>& own_lanes) {
  std::vector<LaneStrip> out;
  for (const std::string& id : sumo.laneIDs()) {
    if (own_lanes.count(id)) continue;
    std::vector<Point2> shape = sumo.laneShape(id);
    dropRepeatedVertices(shape, Closure::Open);
    // A lane without length or width is no strip (validate(LaneStrip) would refuse it).
    if (shape.size() < 2 || !comesWithin(shape, centre, radius_m) || !passengerCarsMayUse(sumo, id)) continue;
    const double half_width_m = 0.5 * sumo.laneWidth(id);
    if (!(half_width_m > 0.0)) continue;
    out.push_back(LaneStrip{.id = id, .centreline = std::move(shape), .half_width_m = half_width_m});
  }
  return out;
}

}  // namespace hypark
