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

// To the box of half width `h` around the stretch a → b (0 inside).
double toBox(const Point2& p, const Point2& a, const Point2& b, double h) {
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  if (len == 0.0) return std::numeric_limits<double>::infinity();
  const double ux = (b.x - a.x) / len, uy = (b.y - a.y) / len;
  const double t = (p.x - a.x) * ux + (p.y - a.y) * uy, n = -(p.x - a.x) * uy + (p.y - a.y) * ux;
  return std::hypot(std::max({0.0, -t, t - len}), std::max(0.0, std::abs(n) - h));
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
      // As the collision world has it: a box with square ends per stretch,
      // a cylinder at every inner vertex.
      for (std::size_t i = 0; i + 1 < pts.size(); ++i) d = std::min(d, toBox(p, pts[i], pts[i + 1], 0.5 * o.width_m));
      for (std::size_t i = 1; i + 1 < pts.size(); ++i)
        d = std::min(d, std::max(0.0, std::hypot(p.x - pts[i].x, p.y - pts[i].y) - 0.5 * o.width_m));
      continue;
    }
    if (inside(p, pts)) return 0.0;
    for (std::size_t i = 0; i < pts.size(); ++i) d = std::min(d, toSegment(p, pts[i], pts[(i + 1) % pts.size()]));
  }
  return d;
}

}  // namespace hypark::test
