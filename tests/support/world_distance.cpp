#include "support/world_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace hypark::test {

namespace {

double toSegment(const Point2& p, const Point2& a, const Point2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  const double t = len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

// Winding by crossings: the polygons of these tests are simple.
bool inside(const Point2& p, const std::vector<Point2>& ring) {
  bool in = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Point2& a = ring[i];
    const Point2& b = ring[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (b.x - a.x) * (p.y - a.y) / (b.y - a.y)) in = !in;
  }
  return in;
}

}  // namespace

double distanceToWorld(const Point2& p, const WorldSpec& world) {
  const Bounds& b = world.bounds;
  double d = std::min({p.x - b.min_x, b.max_x - p.x, p.y - b.min_y, b.max_y - p.y});
  if (d <= 0.0) return 0.0;
  for (const Obstacle& o : world.obstacles) {
    const std::vector<Point2>& pts = o.points;
    if (o.kind == ObstacleKind::Wall) {
      for (std::size_t i = 0; i + 1 < pts.size(); ++i)
        d = std::min(d, std::max(0.0, toSegment(p, pts[i], pts[i + 1]) - 0.5 * o.width_m));
      continue;
    }
    if (inside(p, pts)) return 0.0;
    for (std::size_t i = 0; i < pts.size(); ++i) d = std::min(d, toSegment(p, pts[i], pts[(i + 1) % pts.size()]));
  }
  return d;
}

}  // namespace hypark::test
