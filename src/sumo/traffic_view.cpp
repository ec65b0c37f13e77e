#include "sumo/traffic_view.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/polygon.h"
#include "sumo/parking_area_xml.h"
#include "sumo/sumo_bridge.h"
#include "sumo/sumo_pose.h"
#include "sumo/world_extraction.h"

namespace hypark {

namespace {

double pointSegmentDistance(const Point2& p, const Point2& a, const Point2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  const double t = len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

bool insideConvex(const Point2& p, const Footprint& f) {
  for (std::size_t i = 0; i < f.size(); ++i) {
    const Point2& a = f[i];
    const Point2& b = f[(i + 1) % f.size()];
    if ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x) < 0) return false;
  }
  return true;
}

// Distance between a segment and a convex footprint (0 when they touch).
double segmentFootprintDistance(const Point2& a, const Point2& b, const Footprint& f) {
  if (insideConvex(a, f) || insideConvex(b, f)) return 0.0;
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < f.size(); ++i) {
    const Point2& c = f[i];
    const Point2& e = f[(i + 1) % f.size()];
    if (segmentsIntersect(a, b, c, e)) return 0.0;
    d = std::min({d, pointSegmentDistance(c, a, b), pointSegmentDistance(a, c, e), pointSegmentDistance(b, c, e)});
  }
  return d;
}

// Where the vehicle's front bumper will go along its lanes: from where it
// is, the rest of its lane, then the lanes SUMO means it to continue on
// (straight across the junctions between them), until `ahead_m` is covered.
std::vector<Point2> routeAhead(const SumoBridge& sumo, const std::string& id, const Point2& front, double ahead_m) {
  std::vector<Point2> out{front};
  if (ahead_m <= 0.0) return out;
  const std::string lane = sumo.laneID(id);
  if (lane.empty()) return out;
  double covered = 0.0;
  auto push = [&](const Point2& p) {
    covered += std::hypot(p.x - out.back().x, p.y - out.back().y);
    out.push_back(p);
  };
  // The shape from `from_m` along it on (from its first point when < 0).
  auto append = [&](const std::vector<Point2>& shape, double from_m) {
    if (from_m < 0 && !shape.empty()) push(shape.front());
    double along = 0.0;
    for (std::size_t i = 1; i < shape.size() && covered < ahead_m; ++i) {
      along += std::hypot(shape[i].x - shape[i - 1].x, shape[i].y - shape[i - 1].y);
      if (along > from_m) push(shape[i]);
    }
  };
  const LaneGeometry shape{sumo.laneShape(lane)};
  // SUMO's lane position is along its (possibly declared) length, the shape may differ.
  const double length = sumo.laneLength(lane);
  append(shape.shape, length > 0 ? sumo.lanePosition(id) * shape.length() / length : 0.0);
  for (const std::string& next : sumo.laneContinuation(id)) {
    if (covered >= ahead_m) break;
    if (next != lane) append(sumo.laneShape(next), -1.0);
  }
  return out;
}

/// Queued behind the ego: leaders in a row up to it.
constexpr int kMaxQueueBehind = 8;

/// How far `id` can drive when the ego is ahead of it along its lanes, a few
/// drivers in between or none: its gap to its leader plus how far that one
/// can drive. None of them drives past the ego's rear, so a driver at the back
/// of a queue the ego holds up cannot meet it (infinite: not behind the ego).
/// `leaders` keeps the leaders asked for already: the drivers of one queue
/// share the rest of it.
double travelBehind(const SumoBridge& sumo, const std::string& id, const std::string& ego_id, double radius_m,
                    std::map<std::string, std::pair<std::string, double>>& leaders) {
  double travel = 0.0;
  std::string at = id;
  for (int i = 0; i < kMaxQueueBehind; ++i) {
    auto known = leaders.find(at);
    if (known == leaders.end()) known = leaders.emplace(at, sumo.leader(at, radius_m)).first;
    const std::pair<std::string, double> leader = known->second;
    if (leader.first.empty()) break;
    travel += std::max(0.0, leader.second);
    if (leader.first == ego_id) return travel;
    at = leader.first;
  }
  return std::numeric_limits<double>::infinity();
}

}  // namespace

std::vector<MovingVehicle> vehiclesNear(const SumoBridge& sumo, const Point2& centre, double radius_m,
                                        const std::string& ego_id, const std::set<std::string>& static_ids,
                                        bool trust_following, double route_ahead_m) {
  std::vector<MovingVehicle> out;
  std::map<std::string, std::pair<std::string, double>> leaders;
  for (const std::string& id : sumo.vehicleIDs()) {
    // The static checker has those parked when the plan was made, while they stay parked.
    if (id == ego_id || (static_ids.count(id) && sumo.isParked(id))) continue;
    const SumoPose p = sumo.pose(id);
    if (std::hypot(p.x - centre.x, p.y - centre.y) > radius_m) continue;
    const double theta = mathHeadingFromNavigation(p.angle_deg);
    const double v = sumo.speed(id);
    MovingVehicle m{id, vehicleFootprint(sumo, id), v * std::cos(theta), v * std::sin(theta)};
    m.route = routeAhead(sumo, id, {p.x, p.y}, route_ahead_m);
    m.accel_mps2 = sumo.accel(id);
    m.max_speed_mps = sumo.allowedSpeed(id);
    if (trust_following) m.max_travel_m = travelBehind(sumo, id, ego_id, radius_m, leaders);
    out.push_back(std::move(m));
  }
  return out;
}

std::vector<NearbyVehicle> asNearby(const std::vector<MovingVehicle>& vehicles) {
  std::vector<NearbyVehicle> out;
  for (const MovingVehicle& v : vehicles) out.push_back({v.id, v.footprint, std::hypot(v.vx_mps, v.vy_mps)});
  return out;
}

LaneStrips::LaneStrips(const SumoBridge& sumo, const Point2& centre, double radius_m) {
  for (const std::string& id : sumo.laneIDs()) {
    Strip s{{}, 0.5 * sumo.laneWidth(id)};
    bool near = false;
    for (const Point2& p : sumo.laneShape(id)) {
      s.centreline.push_back({p.x, p.y});
      near = near || std::hypot(p.x - centre.x, p.y - centre.y) <= radius_m;
    }
    for (std::size_t i = 1; !near && i < s.centreline.size(); ++i)
      near = pointSegmentDistance(centre, s.centreline[i - 1], s.centreline[i]) <= radius_m;
    if (near && !s.centreline.empty()) strips_.push_back(std::move(s));
  }
}

bool LaneStrips::contains(const Point2& p) const {
  for (const Strip& s : strips_)
    for (std::size_t i = 1; i < s.centreline.size(); ++i)
      if (pointSegmentDistance(p, s.centreline[i - 1], s.centreline[i]) <= s.half_width_m) return true;
  return false;
}

bool LaneStrips::covers(const Footprint& f) const {
  for (const Strip& s : strips_)
    for (std::size_t i = 1; i < s.centreline.size(); ++i)
      if (segmentFootprintDistance(s.centreline[i - 1], s.centreline[i], f) < s.half_width_m) return true;
  return false;
}

}  // namespace hypark
