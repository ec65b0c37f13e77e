#pragma once

#include <string>
#include <vector>

#include "core/pose2.h"

namespace hypark {

enum class ObstacleKind {
  Polygon,  ///< closed simple polygon, convex or not
  Wall,     ///< open polyline of a given width (kerb, wall, unfilled SUMO polygon)
  Car,      ///< a vehicle's footprint rectangle (4 points)
};

/// An obstacle as described by its source (SUMO, TPCAP, a problem file).
struct Obstacle {
  ObstacleKind kind{ObstacleKind::Polygon};
  std::string id;
  std::vector<Point2> points;
  double width_m{0.0};  ///< Wall only
};

/// Axis-aligned area the car's footprint must stay inside.
struct Bounds {
  double min_x{0.0};
  double min_y{0.0};
  double max_x{0.0};
  double max_y{0.0};
  bool contains(const Point2& p) const { return p.x >= min_x && p.x <= max_x && p.y >= min_y && p.y <= max_y; }
  double width() const { return max_x - min_x; }
  double height() const { return max_y - min_y; }
};

/// Everything static the planner sees: obstacles and the usable area.
struct WorldSpec {
  std::vector<Obstacle> obstacles;
  Bounds bounds;
};

}  // namespace hypark
