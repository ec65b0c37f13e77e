#include "collision/convex_decomposition.h"

#include <algorithm>
#include <stdexcept>

#include "core/polygon.h"

namespace hypark {

namespace {

bool insideTriangle(const Point2& p, const Point2& a, const Point2& b, const Point2& c) {
  return orientation(a, b, p) >= 0 && orientation(b, c, p) >= 0 && orientation(c, a, p) >= 0;
}

}  // namespace

std::vector<std::vector<Point2>> convexPieces(const std::vector<Point2>& polygon) {
  if (polygon.size() < 3) throw std::invalid_argument("convexPieces: a polygon needs at least 3 vertices");
  if (isConvexPolygon(polygon)) return {polygon};
  std::vector<Point2> ring = polygon;
  if (signedArea(ring) < 0) std::reverse(ring.begin(), ring.end());
  std::vector<std::vector<Point2>> out;
  // Ear clipping on a counter-clockwise ring: O(n³) worst case, fine for the
  // few dozen vertices of a lot's obstacle.
  while (ring.size() > 3) {
    const std::size_t n = ring.size();
    bool clipped = false;
    for (std::size_t i = 0; i < n && !clipped; ++i) {
      const Point2& a = ring[(i + n - 1) % n];
      const Point2& b = ring[i];
      const Point2& c = ring[(i + 1) % n];
      if (orientation(a, b, c) <= 0) continue;  // reflex or degenerate corner: not an ear
      bool empty = true;
      for (std::size_t j = 0; j < n && empty; ++j) {
        if (j == i || j == (i + 1) % n || j == (i + n - 1) % n) continue;
        if (insideTriangle(ring[j], a, b, c)) empty = false;
      }
      if (!empty) continue;
      out.push_back({a, b, c});
      ring.erase(ring.begin() + static_cast<long>(i));
      clipped = true;
    }
    // Only collinear runs remain: drop one collinear vertex and go on.
    if (!clipped) {
      for (std::size_t i = 0; i < n; ++i)
        if (orientation(ring[(i + n - 1) % n], ring[i], ring[(i + 1) % n]) == 0) {
          ring.erase(ring.begin() + static_cast<long>(i));
          clipped = true;
          break;
        }
      if (!clipped) throw std::invalid_argument("convexPieces: polygon is not simple");
    }
  }
  if (std::abs(signedArea(ring)) > 0) out.push_back(ring);
  return out;
}

}  // namespace hypark
