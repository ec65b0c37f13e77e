#include "support/path_checker.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <vector>

namespace hypark::test {

namespace {

double cross(const Point2& o, const Point2& a, const Point2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

bool properOrTouching(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  if (((d1 > 0) != (d2 > 0)) && d1 != 0 && d2 != 0 && ((d3 > 0) != (d4 > 0)) && d3 != 0 && d4 != 0) return true;
  auto on = [](const Point2& p, const Point2& s, const Point2& e) {
    return std::min(s.x, e.x) <= p.x && p.x <= std::max(s.x, e.x) && std::min(s.y, e.y) <= p.y &&
           p.y <= std::max(s.y, e.y);
  };
  return (d1 == 0 && on(a, c, d)) || (d2 == 0 && on(b, c, d)) || (d3 == 0 && on(c, a, b)) || (d4 == 0 && on(d, a, b));
}

// Even-odd rule; works for non-convex polygons.
bool pointInPolygon(const Point2& p, const std::vector<Point2>& poly) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Point2& a = poly[i];
    const Point2& b = poly[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

bool polygonsOverlap(const std::vector<Point2>& a, const std::vector<Point2>& b) {
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j)
      if (properOrTouching(a[i], a[(i + 1) % a.size()], b[j], b[(j + 1) % b.size()])) return true;
  return pointInPolygon(a[0], b) || pointInPolygon(b[0], a);
}

double pointSegmentDistance(const Point2& p, const Point2& a, const Point2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

// A wall is the set of points within width/2 of its polyline: the footprint
// overlaps it iff the polygon contains a polyline point or an edge comes closer.
bool wallOverlaps(const std::vector<Point2>& rect, const Obstacle& wall) {
  const double half = 0.5 * wall.width_m;
  for (std::size_t k = 0; k + 1 < wall.points.size(); ++k) {
    // The wall's rectangle stretch (without rounded ends, like the planner's).
    const Point2& a = wall.points[k];
    const Point2& b = wall.points[k + 1];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    if (len == 0) continue;
    const double nx = -(b.y - a.y) / len * half, ny = (b.x - a.x) / len * half;
    const std::vector<Point2> stretch{
        {a.x + nx, a.y + ny}, {b.x + nx, b.y + ny}, {b.x - nx, b.y - ny}, {a.x - nx, a.y - ny}};
    if (polygonsOverlap(rect, stretch)) return true;
  }
  for (std::size_t k = 1; k + 1 < wall.points.size(); ++k) {
    const Point2& v = wall.points[k];
    if (pointInPolygon(v, rect)) return true;
    for (std::size_t i = 0; i < rect.size(); ++i)
      if (pointSegmentDistance(v, rect[i], rect[(i + 1) % rect.size()]) <= half) return true;
  }
  return false;
}

std::vector<Point2> footprint(const CarModel& car, const Pose2& p) {
  const double c = std::cos(p.theta), s = std::sin(p.theta);
  const double back = -car.rear_overhang_m, front = car.wheelbase_m + car.front_overhang_m, half = 0.5 * car.width_m;
  std::vector<Point2> out;
  for (auto [lx, ly] :
       std::array<std::pair<double, double>, 4>{{{back, -half}, {front, -half}, {front, half}, {back, half}}})
    out.push_back({p.x + c * lx - s * ly, p.y + s * lx + c * ly});
  return out;
}

std::string str(const Pose2& p) {
  std::ostringstream o;
  o.precision(12);
  o << "(" << p.x << ", " << p.y << ", " << p.theta << ")";
  return o.str();
}

// 1e-6 m, or a few steps of the double grid where the coordinates are too
// large for that: around 1e10 m neighbouring doubles are ~2e-6 m apart, so
// two computations of one joint cannot agree to 1e-6 m there. Headings are
// small numbers and keep the plain tolerance.
double positionTolerance(const Pose2& a, const Pose2& b, double tol) {
  const double mag = std::max({std::abs(a.x), std::abs(a.y), std::abs(b.x), std::abs(b.y)});
  return std::max(tol, 4.0 * (std::nextafter(mag, INFINITY) - mag));
}

bool posesMeet(const Pose2& a, const Pose2& b, double tol) {
  return std::hypot(a.x - b.x, a.y - b.y) <= positionTolerance(a, b, tol) &&
         std::abs(normalizeAngle(a.theta - b.theta)) <= tol;
}

}  // namespace

PathCheck checkPath(const Path& path, const PlanProblem& problem, double spacing_m) {
  auto fail = [](std::string why) { return PathCheck{false, std::move(why)}; };
  if (path.empty()) return fail("empty path");
  const auto& segs = path.segments();
  if (!posesMeet(path.start(), problem.start, 1e-6))
    return fail("path starts at " + str(path.start()) + ", not at the start " + str(problem.start));
  if (!posesMeet(path.end(), problem.goal, 1e-6))
    return fail("path ends at " + str(path.end()) + ", not at the goal " + str(problem.goal));
  const double kmax = std::tan(problem.car.max_steer_rad) / problem.car.wheelbase_m;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    if (!(segs[i].length_m > 0) || !std::isfinite(segs[i].length_m))
      return fail("segment " + std::to_string(i) + " has length " + std::to_string(segs[i].length_m));
    if (std::abs(segs[i].curvature) > kmax * (1 + 1e-9))
      return fail("segment " + std::to_string(i) + " curvature " + std::to_string(segs[i].curvature) +
                  " exceeds 1/R_min = " + std::to_string(kmax));
    if (i > 0 && !posesMeet(segs[i - 1].end(), segs[i].start, 1e-6))
      return fail("segments " + std::to_string(i - 1) + " and " + std::to_string(i) +
                  " do not meet: " + str(segs[i - 1].end()) + " vs " + str(segs[i].start));
  }
  const Bounds& bd = problem.world.bounds;
  // The lazy obstacles (standing vehicles) are obstacles like the others.
  std::vector<Obstacle> obstacles = problem.world.obstacles;
  obstacles.insert(obstacles.end(), problem.lazy_obstacles.begin(), problem.lazy_obstacles.end());
  double s0 = 0;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const int n = std::max(1, static_cast<int>(std::ceil(segs[i].length_m / spacing_m)));
    for (int j = 0; j <= n; ++j) {
      const Pose2 p = segs[i].poseAt(segs[i].length_m * j / n);
      const auto rect = footprint(problem.car, p);
      for (const Point2& c : rect)
        if (c.x < bd.min_x || c.x > bd.max_x || c.y < bd.min_y || c.y > bd.max_y)
          return fail("footprint leaves the bounds at s = " + std::to_string(s0 + segs[i].length_m * j / n));
      for (const Obstacle& ob : obstacles) {
        const bool hit = ob.kind == ObstacleKind::Wall ? wallOverlaps(rect, ob) : polygonsOverlap(rect, ob.points);
        if (hit)
          return fail("footprint at " + str(p) + " (s = " + std::to_string(s0 + segs[i].length_m * j / n) +
                      " m) overlaps obstacle '" + ob.id + "'");
      }
    }
    s0 += segs[i].length_m;
  }
  return {};
}

}  // namespace hypark::test
