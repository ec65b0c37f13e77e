#pragma once

#include <vector>

#include "core/pose2.h"

namespace hypark {

/// Twice the signed area of the triangle (o, a, b): > 0 when a → b turns
/// counter-clockwise around o.
inline double orientation(const Point2& o, const Point2& a, const Point2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

/// The signed area (m²) of a closed polygon; > 0 when counter-clockwise.
double signedArea(const std::vector<Point2>& poly);

/// True when no two non-adjacent edges of the closed polygon touch or cross.
bool isSimplePolygon(const std::vector<Point2>& poly);

/// True when the closed polygon is convex (collinear vertices allowed).
bool isConvexPolygon(const std::vector<Point2>& poly);

/// Whether segments [a,b] and [c,d] intersect (touching counts).
bool segmentsIntersect(const Point2& a, const Point2& b, const Point2& c, const Point2& d);

}  // namespace hypark
