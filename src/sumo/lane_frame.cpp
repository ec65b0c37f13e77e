#include "sumo/lane_frame.h"

#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "sumo/goal_resolution.h"
#include "sumo/sumo_bridge.h"

namespace hypark {

double LaneFrame::along(const Point2& p) const {
  return (p.x - origin.x) * std::cos(theta) + (p.y - origin.y) * std::sin(theta);
}
double LaneFrame::across(const Point2& p) const {
  return -(p.x - origin.x) * std::sin(theta) + (p.y - origin.y) * std::cos(theta);
}

double LaneFrame::rearMost(const Footprint& f) const {
  std::vector<std::pair<double, double>> poly;  // (along, across)
  for (const Point2& c : f) poly.push_back({along(c), across(c)});
  for (const double side : {half_width_m, -half_width_m}) {  // across <= hw, then across >= -hw
    std::vector<std::pair<double, double>> kept;
    auto inside = [&](const std::pair<double, double>& q) { return side > 0 ? q.second <= side : q.second >= side; };
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const auto& a = poly[i];
      const auto& b = poly[(i + 1) % poly.size()];
      if (inside(a)) kept.push_back(a);
      if (inside(a) != inside(b)) {
        const double t = (side - a.second) / (b.second - a.second);
        kept.push_back({a.first + t * (b.first - a.first), side});
      }
    }
    poly = std::move(kept);
    if (poly.empty()) return std::numeric_limits<double>::infinity();
  }
  double r = std::numeric_limits<double>::infinity();
  for (const auto& q : poly) r = std::min(r, q.first);
  return r;
}

std::optional<LaneFrame> LaneFrames::at(const SumoBridge& sumo, const SumoPose& front) {
  const SumoRoadPosition road = sumo.convertRoad({front.x, front.y});
  if (road.edge_id.empty() || road.lane_index < 0) return std::nullopt;
  const std::string lane = road.edge_id + "_" + std::to_string(road.lane_index);
  auto it = lanes_.find(lane);
  if (it == lanes_.end()) it = lanes_.emplace(lane, laneGeometry(sumo, lane)).first;
  const LanePoint at = it->second.at(road.pos_m);
  return LaneFrame{at.point, at.theta, 0.5 * it->second.width_m, road.pos_m};
}

}  // namespace hypark
