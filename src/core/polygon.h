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

/// The closed outline of `points` as sources write it: consecutive repeats
/// dropped, and a last point equal to the first (SUMO closes filled shapes
/// that way) dropped too.
std::vector<Point2> outlineOf(const std::vector<Point2>& points);

/// `points` minus `origin`: the geometry tests above multiply coordinates,
/// and at ~1e9 m those products lose every digit that matters.
std::vector<Point2> relativeTo(const std::vector<Point2>& points, const Point2& origin);

/// True when the closed polygon encloses no area: fewer than 3 points, or all
/// on one line to rounding (a symmetric bow-tie, whose signed area is 0 too,
/// does enclose area). Judged relative to its first vertex so a shape
/// far from the origin is judged like the same one near 0.
bool hasZeroArea(const std::vector<Point2>& poly);

/// Whether `p` lies inside the closed simple polygon or on its outline.
bool containsPoint(const std::vector<Point2>& poly, const Point2& p);

/// Whether segments [a,b] and [c,d] intersect (touching counts).
bool segmentsIntersect(const Point2& a, const Point2& b, const Point2& c, const Point2& d);

}  // namespace hypark
