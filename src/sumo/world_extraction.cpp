#include "sumo/world_extraction.h"

#include <algorithm>
#include <cmath>

#include "core/polygon.h"
#include "sumo/parking_area_xml.h"
#include "sumo/sumo_bridge.h"
#include "sumo/sumo_pose.h"

namespace hypark {

Footprint vehicleFootprint(const SumoBridge& sumo, const std::string& id) {
  const SumoPose front = sumo.pose(id);
  const double theta = mathHeadingFromNavigation(front.angle_deg);
  const double length = sumo.length(id), half = 0.5 * sumo.width(id);
  const double c = std::cos(theta), s = std::sin(theta);
  Footprint f;
  std::size_t k = 0;
  for (const auto& [lx, ly] : {std::pair{-length, -half}, {0.0, -half}, {0.0, half}, {-length, half}})
    f[k++] = {front.x + c * lx - s * ly, front.y + s * lx + c * ly};
  return f;
}

WorldSpec extractWorld(const SumoBridge& sumo, const WorldExtractionOptions& o) {
  WorldSpec world;
  for (const std::string& id : sumo.polygonIDs()) {
    const std::string type = sumo.polygonType(id);
    if (std::find(o.ignore_polygon_types.begin(), o.ignore_polygon_types.end(), type) != o.ignore_polygon_types.end())
      continue;
    bool filled = sumo.polygonFilled(id);
    std::vector<Point2> pts = sumo.polygonShape(id);
    // SUMO takes NaN in a shape and draws a filled outline that crosses
    // itself; neither is an obstacle anyone can plan around. (checkSumoInputs
    // names the file for shapes in x,y; these are the ones SUMO converted.)
    for (const Point2& p : pts)
      if (!std::isfinite(p.x) || !std::isfinite(p.y))
        throw SumoInputError("polygon \"" + id + "\": its shape has a coordinate that is not a finite number");
    // SUMO closes filled shapes by repeating the first point, and files
    // repeat points; checkSumoInputs counted these per file, so dropping
    // them here (at every extraction) stays silent.
    dropRepeatedVertices(pts, filled ? Closure::Closed : Closure::Open);
    if (pts.size() < 2)
      throw SumoInputError("polygon \"" + id + "\": its shape has " +
                           (pts.size() == 1 ? std::string("1 distinct point") : std::string("no points")) +
                           ", an obstacle needs at least 2");
    if (filled) {
      // A filled shape of zero area is a line (a kerb drawn as a polygon):
      // it stays an obstacle, as a wall along its points.
      if (hasZeroArea(pts)) {
        filled = false;
        if (pts.size() > 1) pts.push_back(pts.front());
      } else if (!isSimplePolygon(relativeTo(pts, pts.front()))) {
        throw SumoInputError("polygon \"" + id + "\" is filled but its shape crosses itself, so it has no inside");
      }
    }
    if (filled) {
      world.obstacles.push_back({.kind = ObstacleKind::Polygon, .id = id, .points = std::move(pts), .width_m = 0.0});
    } else {
      world.obstacles.push_back({.kind = ObstacleKind::Wall,
                                 .id = id,
                                 .points = std::move(pts),
                                 .width_m = std::max(0.01, sumo.polygonLineWidth(id))});
    }
  }
  for (const std::string& id : sumo.vehicleIDs()) {
    if (id == o.ego_id) continue;
    const bool parked = (sumo.stopState(id) & 2) != 0;
    if (!parked && sumo.speed(id) >= o.standing_speed_mps) continue;
    Obstacle car{.kind = ObstacleKind::Car, .id = id, .points = {}, .width_m = 0.0};
    const Footprint f = vehicleFootprint(sumo, id);
    car.points.assign(f.begin(), f.end());
    world.obstacles.push_back(std::move(car));
  }
  if (o.boundary && !o.boundary->empty()) {
    const auto& b = *o.boundary;
    world.bounds = {b[0].x, b[0].y, b[0].x, b[0].y};
    for (const Point2& p : b)
      world.bounds = {std::min(world.bounds.min_x, p.x), std::min(world.bounds.min_y, p.y),
                      std::max(world.bounds.max_x, p.x), std::max(world.bounds.max_y, p.y)};
  } else {
    const std::vector<Point2> box = sumo.netBoundary();
    if (box.size() >= 2) world.bounds = {box[0].x, box[0].y, box[1].x, box[1].y};
  }
  return world;
}

}  // namespace hypark
