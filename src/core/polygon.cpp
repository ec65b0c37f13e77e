#include "core/polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hypark {

namespace {

bool onSegment(const Point2& p, const Point2& a, const Point2& b) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

}  // namespace

bool sameVertex(const Point2& a, const Point2& b) {
  constexpr double kSameVertex_m = 1e-9;
  constexpr double kRoundingUnits = 4.0;
  const double scale = std::max({std::abs(a.x), std::abs(a.y), std::abs(b.x), std::abs(b.y)});
  const double tolerance = std::max(kSameVertex_m, kRoundingUnits * std::numeric_limits<double>::epsilon() * scale);
  return std::abs(a.x - b.x) <= tolerance && std::abs(a.y - b.y) <= tolerance;
}

std::size_t dropRepeatedVertices(std::vector<Point2>& points, Closure closure) {
  const std::size_t before = points.size();
  std::size_t kept = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (kept == 0 || !sameVertex(points[kept - 1], points[i])) points[kept++] = points[i];
  points.resize(kept);
  if (closure == Closure::Closed)
    while (points.size() > 1 && sameVertex(points.back(), points.front())) points.pop_back();
  return before - points.size();
}

void DroppedVertices::add(std::size_t dropped) {
  vertices += dropped;
  if (dropped > 0) ++polygons;
}

std::string droppedVerticesNote(const std::string& source, const DroppedVertices& dropped) {
  if (dropped.vertices == 0) return "";
  return source + ": " + std::to_string(dropped.vertices) +
         (dropped.vertices == 1 ? " repeated vertex" : " repeated vertices") + " dropped in " +
         std::to_string(dropped.polygons) + (dropped.polygons == 1 ? " polygon" : " polygons");
}

std::vector<Point2> outlineOf(const std::vector<Point2>& points) {
  std::vector<Point2> out = points;
  dropRepeatedVertices(out, Closure::Closed);
  return out;
}

std::vector<Point2> relativeTo(const std::vector<Point2>& points, const Point2& origin) {
  std::vector<Point2> out;
  out.reserve(points.size());
  for (const Point2& p : points) out.push_back({p.x - origin.x, p.y - origin.y});
  return out;
}

bool hasZeroArea(const std::vector<Point2>& poly) {
  if (poly.size() < 3) return true;
  // All points on one line, not a signed area of 0: the two lobes of a
  // symmetric bow-tie cancel to 0 as well, and that shape is no line.
  const std::vector<Point2> local = relativeTo(poly, poly.front());
  const Point2* far = &local.front();
  for (const Point2& p : local)
    if (std::hypot(p.x, p.y) > std::hypot(far->x, far->y)) far = &p;
  const double extent = std::hypot(far->x, far->y);
  for (const Point2& p : local)
    if (std::abs(orientation(local.front(), *far, p)) > 1e-12 * extent * extent) return false;
  return true;
}

bool containsPoint(const std::vector<Point2>& poly, const Point2& p) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Point2& a = poly[i];
    const Point2& b = poly[j];
    if (orientation(a, b, p) == 0.0 && onSegment(p, a, b)) return true;
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

double signedArea(const std::vector<Point2>& poly) {
  double a = 0.0;
  for (std::size_t i = 0, n = poly.size(); i < n; ++i) {
    const Point2& p = poly[i];
    const Point2& q = poly[(i + 1) % n];
    a += p.x * q.y - q.x * p.y;
  }
  return 0.5 * a;
}

bool segmentsIntersect(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const double d1 = orientation(c, d, a);
  const double d2 = orientation(c, d, b);
  const double d3 = orientation(a, b, c);
  const double d4 = orientation(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  if (d1 == 0 && onSegment(a, c, d)) return true;
  if (d2 == 0 && onSegment(b, c, d)) return true;
  if (d3 == 0 && onSegment(c, a, b)) return true;
  if (d4 == 0 && onSegment(d, a, b)) return true;
  return false;
}

bool isSimplePolygon(const std::vector<Point2>& poly) {
  const std::size_t n = poly.size();
  if (n < 3) return false;
  for (std::size_t i = 0; i < n; ++i) {
    if (poly[i] == poly[(i + 1) % n]) return false;  // repeated vertex: a zero-length edge
    for (std::size_t j = i + 1; j < n; ++j) {
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      if (adjacent) continue;
      if (segmentsIntersect(poly[i], poly[(i + 1) % n], poly[j], poly[(j + 1) % n])) return false;
    }
  }
  return true;
}

bool isConvexPolygon(const std::vector<Point2>& poly) {
  const std::size_t n = poly.size();
  if (n < 3) return false;
  int sign = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double c = orientation(poly[i], poly[(i + 1) % n], poly[(i + 2) % n]);
    if (c == 0.0) continue;
    const int s = c > 0 ? 1 : -1;
    if (sign == 0) sign = s;
    if (s != sign) return false;
  }
  return sign != 0;
}

}  // namespace hypark
